#pragma once
// calibration.json and calibration.yaml. Schema (JSON; YAML has the same keys):
//   "status": "ok" | "failed",  "failure_reason": "..." (when failed),
//   "T_camera_lidar": 4x4 row-major,  "T_lidar_camera": its inverse,
//   "translation": [x, y, z],  "quaternion": {"x", "y", "z", "w"}   (both of T_camera_lidar, metres),
//   "lidar_in_camera" / "camera_in_lidar": {"translation", "quaternion_xyzw", "roll_pitch_yaw_deg"},
//   "ros_static_transform": {"camera_to_lidar": "x y z qx qy qz qw camera lidar", ...}  (tf2 argument order),
//   "uncertainty": {"std_rotation_deg": [rx, ry, rz], "std_translation_m": [tx, ty, tz], "covariance": 6x6},
//   "warnings": [...], "feature_counts": {...}, "stage_seconds": {...}, "statistics": {...}.
#include <filesystem>

#include "raves/core/calibration_result.hpp"

namespace raves {

void writeCalibrationJson(const std::filesystem::path& path, const CalibrationResult& result);
void writeCalibrationYaml(const std::filesystem::path& path, const CalibrationResult& result);
/// Reads either form back (readExtrinsic takes these files too, for the transform alone).
CalibrationResult readCalibration(const std::filesystem::path& path);

}  // namespace raves
