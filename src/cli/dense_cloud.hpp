#pragma once
// Dense evidence from several clouds for calibrate and map: the scans of a static rig accumulated, or the
// sweeps of a moving rig built into a local map, moving objects removed either way, with progress and a
// one-line report of what was removed. Clouds stored in a vehicle's frame are merged as seen from their LiDAR
// (the moving-point vote looks along its rays, the deskewing reads azimuths about it) and put back in their frame.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/mapping/local_map.hpp"

namespace raves::cli {

/// Where a spinning LiDAR sits in the scans' frame when the first of several shows it away from the origin
/// (sensor_origin.hpp), logged; nothing for one scan, whose calibration looks for itself.
std::optional<Eigen::Vector3d> lidarAwayFromOrigin(const std::vector<PointCloud>& scans);

/// One scan is returned as it is; several are merged with moving points voted out, seen from `lidar_position`.
PointCloud accumulateScans(std::vector<PointCloud> scans, const Eigen::Vector3d& lidar_position);

/// The local map in the frame of sweep `options.reference_sweep` (default the middle one), built from
/// `lidar_position` and put back in the sweeps' frame with its trajectory.
mapping::LocalMap buildMap(std::vector<PointCloud> sweeps, mapping::LocalMapOptions options,
                           const Eigen::Vector3d& lidar_position);

}  // namespace raves::cli
