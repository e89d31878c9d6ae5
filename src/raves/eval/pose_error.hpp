#pragma once
// Errors of an estimated extrinsic against a ground truth, in the camera frame.
#include <Eigen/Geometry>

namespace raves {

struct PoseError {
  double rotation_deg = 0;               ///< angle of R_est * R_gt^T
  Eigen::Vector3d rotation_rpy_deg;      ///< roll, pitch, yaw of R_est * R_gt^T
  double translation_m = 0;              ///< |t_est - t_gt|
  Eigen::Vector3d translation_xyz_m;     ///< t_est - t_gt
};

PoseError poseError(const Eigen::Isometry3d& estimate_T_camera_lidar, const Eigen::Isometry3d& truth_T_camera_lidar);

}  // namespace raves
