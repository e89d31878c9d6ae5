#pragma once
// Several scans of a static rig merged into one denser cloud, without what moved between them (a person
// walking by, a board carried around): the scans share one frame, so only the vote is needed.
#include <cstddef>
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/mapping/moving_points.hpp"

namespace raves::mapping {

struct StaticAccumulation {
  PointCloud cloud;  ///< the kept points of all scans, channels as PointCloud::append keeps them
  std::size_t removed = 0;
  std::vector<std::size_t> removed_per_scan;
};

StaticAccumulation accumulateStatic(const std::vector<PointCloud>& scans, const MovingPointOptions& options = {});

/// The points of `cloud` not flagged in `moving`.
PointCloud withoutFlagged(const PointCloud& cloud, const std::vector<bool>& moving);

}  // namespace raves::mapping
