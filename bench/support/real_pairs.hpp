#pragma once
// The real (cloud, image) pairs of ../shared/data/cases.json with their ground truth, as the diagnosis programs
// read them: every pair except the crops, whose ground truth belongs to the uncropped image.
#include <Eigen/Geometry>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace raves::bench {

struct RealPair {
  std::string id;
  std::filesystem::path cloud, image;
  std::string lidar_format;  ///< e.g. "kitti_bin", "nuscenes_bin", "pcd"
  nlohmann::json camera;     ///< the plain-JSON camera form (camera_io.hpp)
  Eigen::Isometry3d T_camera_lidar;  ///< the ground truth
  nlohmann::json entry;  ///< the whole cases.json entry (checkerboard, notes, ...)
};

/// Empty when `data` has no cases.json.
std::vector<RealPair> realPairs(const std::filesystem::path& data);

}  // namespace raves::bench
