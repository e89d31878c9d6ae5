#include "raves/mapping/static_accumulation.hpp"

namespace raves::mapping {

PointCloud withoutFlagged(const PointCloud& cloud, const std::vector<bool>& moving) {
  std::vector<std::size_t> kept;
  kept.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (!moving[i]) kept.push_back(i);
  return cloud.select(kept);
}

StaticAccumulation accumulateStatic(const std::vector<PointCloud>& scans, const MovingPointOptions& options) {
  std::vector<PlacedScan> placed;
  for (const PointCloud& scan : scans) placed.push_back({&scan.points, Eigen::Isometry3d::Identity()});
  const MovingPointVote vote = voteMovingPoints(placed, options);
  StaticAccumulation result;
  for (std::size_t i = 0; i < scans.size(); ++i) result.cloud.append(withoutFlagged(scans[i], vote.moving[i]));
  result.removed = vote.removed;
  result.removed_per_scan = vote.removed_per_scan;
  return result;
}

}  // namespace raves::mapping
