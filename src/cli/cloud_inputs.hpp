#pragma once
// The --cloud arguments of calibrate and map: each a file, a directory (its point cloud files) or a glob
// pattern, expanded in name order, and read with the non-finite points each file dropped reported.
#include <string>
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/io/point_cloud_io.hpp"

namespace raves::cli {

/// Files in argument order; a directory or pattern contributes its .pcd, .ply and .bin files sorted by name.
/// Throws InputError for a directory or pattern that matches no point cloud file.
std::vector<std::string> expandCloudArguments(const std::vector<std::string>& arguments);

std::vector<PointCloud> readClouds(const std::vector<std::string>& paths, const CloudReadOptions& read);

}  // namespace raves::cli
