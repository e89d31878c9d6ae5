#pragma once
// How well each direction of the extrinsic is observed: the Hessian's covariance widened to what the evidence
// can tell apart, and plain-words statements of its weak directions.
#include <string>
#include <vector>

#include "raves/core/transform.hpp"

namespace raves {

struct UncertaintyThresholds {
  double rotation_deg = 0.3;    ///< a rotation direction with a larger standard deviation is weakly observed
  double translation_m = 0.05;  ///< likewise for translation
};

/// The covariance ([rotation rad, translation m]) with each axis's deviation widened to at least `spread` (how far
/// the pose moves when refined otherwise: on each feature type alone, or from a restart) and, for translation, to
/// `slides` (how far the camera centre can move with about the same alignment): the Hessian alone measures the
/// noise, not the bias.
Matrix6d widenedCovariance(const Matrix6d& covariance, const Vector6d& spread, const Eigen::Vector3d& slides);

/// The weakest rotation and translation eigen-directions of the covariance ([rotation rad, translation m],
/// camera frame), as warnings when they exceed the thresholds.
std::vector<std::string> weakDirectionWarnings(const Matrix6d& covariance, const UncertaintyThresholds& limits = {});

/// "x (right)", "y (down)", "z (forward)" for the camera axis closest to a unit direction, with its sign.
std::string describeCameraDirection(const Eigen::Vector3d& direction);

}  // namespace raves
