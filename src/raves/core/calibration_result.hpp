#pragma once
// What a calibration produces: the transform, whether it can be trusted, how well each axis is observed,
// and the statistics a user needs to judge it. Written as calibration.json / calibration.yaml.
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "raves/core/transform.hpp"

namespace raves {

struct CalibrationResult {
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();
  bool ok = false;
  std::string failure_reason;  ///< why it failed, when !ok

  /// Covariance of the left perturbation [rotation (rad), translation (m)], from the final weighted Hessian.
  std::optional<Matrix6d> covariance;
  std::vector<std::string> warnings;             ///< e.g. weakly observed directions
  std::map<std::string, int> feature_counts;     ///< by feature type
  std::map<std::string, double> stage_seconds;   ///< wall time per pipeline stage
  std::map<std::string, double> statistics;      ///< scores, residuals, iterations ...

  /// Per-axis standard deviations: rotation about x, y, z in degrees, translation along x, y, z in metres.
  std::optional<Vector6d> standardDeviations() const;
};

}  // namespace raves
