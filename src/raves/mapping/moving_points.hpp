#pragma once
// Moving-object removal across scans placed in one frame. Every other scan votes on each point: it votes
// "static" when it has a point in the same voxel (occupancy), and "moving" when it measured past the point
// along the same ray (the point's place was empty when that scan looked: free space). A point is dropped when
// the moving votes win. Scans that did not look there (out of view, occluded, between beams) do not vote, so
// a surface seen by one scan only is kept.
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "raves/mapping/range_image.hpp"

namespace raves::mapping {

struct MovingPointOptions {
  float occupancy_voxel_m = 0.2f;
  /// A scan saw past a point when its nearest range in that direction exceeds the point's by this much...
  float free_margin_m = 0.3f;
  /// ...or by this fraction of the range, whichever is larger (grazing surfaces, range noise).
  float free_margin_fraction = 0.1f;
  RangeImageResolution resolution;
};

/// One scan: points in its sensor frame and the sensor's pose in the common frame.
struct PlacedScan {
  const std::vector<Eigen::Vector3f>* points = nullptr;
  Eigen::Isometry3d T_common_sensor = Eigen::Isometry3d::Identity();
};

struct MovingPointVote {
  std::vector<std::vector<bool>> moving;  ///< per scan, per point
  std::vector<std::size_t> removed_per_scan;
  std::size_t removed = 0;
};

MovingPointVote voteMovingPoints(const std::vector<PlacedScan>& scans, const MovingPointOptions& options = {});

}  // namespace raves::mapping
