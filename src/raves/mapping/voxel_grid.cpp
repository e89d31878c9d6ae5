#include "raves/mapping/voxel_grid.hpp"

#include <unordered_map>

namespace raves::mapping {

std::vector<Eigen::Vector3f> voxelDownsample(const std::vector<Eigen::Vector3f>& points, float size) {
  struct Sum {
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    int count = 0;
  };
  std::unordered_map<std::uint64_t, std::size_t> slot;
  slot.reserve(points.size());
  std::vector<Sum> sums;
  for (const Eigen::Vector3f& p : points) {
    const auto [it, inserted] = slot.try_emplace(voxelKey(p, size), sums.size());
    if (inserted) sums.emplace_back();
    sums[it->second].total += p.cast<double>();
    ++sums[it->second].count;
  }
  std::vector<Eigen::Vector3f> out;
  out.reserve(sums.size());
  for (const Sum& s : sums) out.push_back((s.total / s.count).cast<float>());
  return out;
}

}  // namespace raves::mapping
