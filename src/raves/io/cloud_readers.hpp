#pragma once
// The per-format readers behind readPointCloud (internal to the io module).
#include <filesystem>
#include <string>
#include <vector>

#include "raves/io/point_cloud_io.hpp"

namespace raves::io_detail {

PointCloud readPcd(const std::filesystem::path& path, CloudReadReport* report);
PointCloud readPly(const std::filesystem::path& path, CloudReadReport* report);
/// `fields` as parseBinFields returns them; empty picks KITTI's layout, or nuScenes' for *.pcd.bin.
PointCloud readBin(const std::filesystem::path& path, const std::vector<std::string>& fields,
                   CloudReadReport* report);

}  // namespace raves::io_detail
