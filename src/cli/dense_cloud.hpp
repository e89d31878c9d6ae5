#pragma once
// Dense evidence from several clouds for calibrate and map: the scans of a static rig accumulated, or the
// sweeps of a moving rig built into a local map, moving objects removed either way, with progress and a
// one-line report of what was removed.
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/mapping/local_map.hpp"

namespace raves::cli {

/// One scan is returned as it is; several are merged with moving points voted out.
PointCloud accumulateScans(const std::vector<PointCloud>& scans);

/// The local map in the frame of sweep `options.reference_sweep` (default the middle one).
mapping::LocalMap buildMap(const std::vector<PointCloud>& sweeps, mapping::LocalMapOptions options);

}  // namespace raves::cli
