#pragma once
// T_camera_lidar out of a parsed JSON/YAML document, shared by readExtrinsic and readCalibration (internal).
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>

namespace raves::io_detail {

/// From "T_camera_lidar" (4x4 or 3x4, nested or flat, row-major), else "translation" + "quaternion"
/// {x, y, z, w}, else the inverse of "T_lidar_camera". Throws InputError naming `source`.
Eigen::Isometry3d extrinsicFromDocument(const nlohmann::json& document, const std::string& source);
/// Checks that a 3x4 or 4x4 matrix is a rigid transform (to the precision files print) and returns it.
Eigen::Isometry3d rigidFromMatrix(const Eigen::MatrixXd& M, const std::string& source);

}  // namespace raves::io_detail
