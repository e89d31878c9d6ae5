#pragma once
// Where in its sweep each point was measured, as a phase in [-1/2, 1/2] of one sweep period with 0 at the
// middle of the sweep (where a spinning LiDAR faces forward and the camera of a rig usually fires).
#include <vector>

#include "raves/core/point_cloud.hpp"

namespace raves::mapping {

struct SweepTiming {
  double period_s = 0.1;  ///< one revolution (10 Hz is the default of Velodyne, Ouster and Hesai units)
};

/// From the per-point time where the cloud has it (from the sweep's start when the times lie within one period
/// from zero, else from the earliest point); otherwise from the
/// azimuth, for a LiDAR spinning clockwise seen from above that starts and ends its sweep facing backwards
/// (-x), as Velodyne and Ouster units do and `simulate` models.
std::vector<double> sweepPhases(const PointCloud& cloud, const SweepTiming& timing = {});

}  // namespace raves::mapping
