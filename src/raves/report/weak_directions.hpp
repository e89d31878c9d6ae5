#pragma once
// The least-observed directions of a calibration, from its covariance, in plain words.
#include <string>
#include <vector>

#include "raves/core/transform.hpp"

namespace raves {

/// Above these standard deviations a direction is called weak: 0.2 degrees moves a point 30 m away by ~10 cm,
/// and 2 cm is about what a target-based calibration reaches.
constexpr double kWeakRotationDeg = 0.2;
constexpr double kWeakTranslationM = 0.02;

struct WeakDirection {
  bool rotation = false;       ///< rotation (about `axis`) or translation (along it)
  Eigen::Vector3d axis;        ///< unit, camera frame
  double standard_deviation;   ///< degrees for rotations, metres for translations
  bool weak = false;           ///< above the threshold
  std::string description;     ///< one plain sentence, with advice when weak
};

/// The largest-variance direction of the rotation block and of the translation block of `covariance`
/// (left perturbation [rotation rad, translation m], camera frame), weakest first.
std::vector<WeakDirection> weakestDirections(const Matrix6d& covariance);

}  // namespace raves
