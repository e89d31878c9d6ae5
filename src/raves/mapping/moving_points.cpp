#include "raves/mapping/moving_points.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <unordered_set>

#include "raves/mapping/voxel_grid.hpp"

namespace raves::mapping {

MovingPointVote voteMovingPoints(const std::vector<PlacedScan>& scans, const MovingPointOptions& options) {
  const std::size_t n = scans.size();
  std::vector<RangeImage> images;
  std::vector<std::unordered_set<std::uint64_t>> occupied(n);
  images.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    images.emplace_back(*scans[j].points, options.resolution);
    const Eigen::Isometry3f T = scans[j].T_common_sensor.cast<float>();
    occupied[j].reserve(scans[j].points->size());
    for (const Eigen::Vector3f& p : *scans[j].points) occupied[j].insert(voxelKey(T * p, options.occupancy_voxel_m));
  }
  std::vector<Eigen::Isometry3f> T_sensor_common(n);
  for (std::size_t j = 0; j < n; ++j) T_sensor_common[j] = scans[j].T_common_sensor.inverse().cast<float>();

  MovingPointVote vote;
  vote.moving.resize(n);
  vote.removed_per_scan.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<Eigen::Vector3f>& points = *scans[i].points;
    const Eigen::Isometry3f T_common_i = scans[i].T_common_sensor.cast<float>();
    std::vector<char> moving(points.size(), 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k) {
        const Eigen::Vector3f p = T_common_i * points[k];
        const std::uint64_t key = voxelKey(p, options.occupancy_voxel_m);
        int static_votes = 0, moving_votes = 0;
        for (std::size_t j = 0; j < n; ++j) {
          if (j == i) continue;
          if (occupied[j].count(key)) {
            ++static_votes;
            continue;
          }
          const Eigen::Vector3f in_j = T_sensor_common[j] * p;
          const float range = in_j.norm(), seen = images[j].nearestRange(in_j);
          const float margin = std::max(options.free_margin_m, options.free_margin_fraction * range);
          if (seen > range + margin) ++moving_votes;
        }
        moving[k] = moving_votes > static_votes;
      }
    });
    vote.moving[i].assign(moving.begin(), moving.end());
    vote.removed_per_scan[i] = std::size_t(std::count(moving.begin(), moving.end(), 1));
    vote.removed += vote.removed_per_scan[i];
  }
  return vote;
}

}  // namespace raves::mapping
