#pragma once
// Integer voxel coordinates of points on a regular grid, packed into one hashable key, and the voxel-centroid
// downsampling that registration and map building use to even out the density of near and far points.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace raves::mapping {

/// The voxel of p on a grid of cell `size` (metres), packed as 21 bits per axis (+-1e6 cells).
inline std::uint64_t voxelKey(const Eigen::Vector3f& p, float size) {
  const auto cell = [size](float v) { return std::uint64_t(std::int64_t(std::floor(v / size)) + (1 << 20)) & 0x1fffff; };
  return cell(p.x()) | (cell(p.y()) << 21) | (cell(p.z()) << 42);
}

/// One point per occupied voxel: the centroid of the points in it (order of first occurrence).
std::vector<Eigen::Vector3f> voxelDownsample(const std::vector<Eigen::Vector3f>& points, float size);

}  // namespace raves::mapping
