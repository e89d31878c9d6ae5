#pragma once
// Plain-words statements about how well each direction of the extrinsic is observed.
#include <string>
#include <vector>

#include "raves/core/transform.hpp"

namespace raves {

struct UncertaintyThresholds {
  double rotation_deg = 0.3;    ///< a rotation direction with a larger standard deviation is weakly observed
  double translation_m = 0.05;  ///< likewise for translation
};

/// The weakest rotation and translation eigen-directions of the covariance ([rotation rad, translation m],
/// camera frame), as warnings when they exceed the thresholds.
std::vector<std::string> weakDirectionWarnings(const Matrix6d& covariance, const UncertaintyThresholds& limits = {});

/// "x (right)", "y (down)", "z (forward)" for the camera axis closest to a unit direction, with its sign.
std::string describeCameraDirection(const Eigen::Vector3d& direction);

}  // namespace raves
