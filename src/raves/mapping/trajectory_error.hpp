#pragma once
// How far an estimated trajectory is from a reference one, pose by pose (both in the same frame, e.g. the
// map frame of a local map and a simulator's reference frame, which are the same LiDAR pose).
#include <Eigen/Geometry>
#include <vector>

namespace raves::mapping {

struct PoseErrors {
  std::vector<double> translation_m, rotation_deg;  ///< one per pose
  double maxTranslation() const;
  double maxRotation() const;
};

/// Errors of T_estimate^-1 * T_reference for each pair; the vectors must have the same length.
PoseErrors poseErrors(const std::vector<Eigen::Isometry3d>& estimate, const std::vector<Eigen::Isometry3d>& reference);

}  // namespace raves::mapping
