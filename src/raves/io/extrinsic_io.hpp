#pragma once
// Extrinsic files. Every option that takes an extrinsic reads any of these (detected by content):
//  - raves-calib's own calibration.json / calibration.yaml (key T_camera_lidar);
//  - the minimal JSON {"T_camera_lidar": [[r00, r01, r02, tx], ..., [0, 0, 0, 1]]} (4x4 row-major);
//  - JSON or YAML with "translation" [x, y, z] and "quaternion" {x, y, z, w} (of T_camera_lidar);
//  - KITTI calibration text: T = [I b; 0 1] * R0_rect * Tr_velo_to_cam with b = K^-1 P2[:, 3], K = P2[:, :3]
//    (the odometry benchmark's "Tr" without R0_rect is taken too);
//  - OpenCalib calib.txt (a "T" 3x4 LiDAR-to-camera block, after K and D).
#include <Eigen/Geometry>
#include <filesystem>

namespace raves {

/// T_camera_lidar from a file. The rotation must be orthonormal to 1e-3 (files print few digits) and is then
/// re-orthonormalised. Throws InputError naming the file and what is wrong.
Eigen::Isometry3d readExtrinsic(const std::filesystem::path& path);
/// The minimal JSON form (ground_truth.json): {"T_camera_lidar": 4x4 row-major}.
void writeExtrinsicJson(const std::filesystem::path& path, const Eigen::Isometry3d& T_camera_lidar);

}  // namespace raves
