#pragma once
// Ring (laser) indices for a spinning-LiDAR sweep that has no ring channel: from the scan order when the
// points come ring by ring (KITTI .bin), else by clustering elevation angles.
#include <cstdint>
#include <string>
#include <vector>

#include "raves/core/point_cloud.hpp"

namespace raves {

struct RingEstimationOptions {
  /// Try the scan order first: a new ring where the azimuth wraps around (a jump of more than 180 degrees).
  bool try_scan_order = true;
  /// Elevation histogram bin (degrees) and the least separation of two rings (degrees). Spinning LiDARs
  /// space beams 0.1-2 degrees apart (HDL-64 ~0.4, VLP-16 2).
  float bin_deg = 0.02f;
  float min_separation_deg = 0.12f;
  /// Points closer than this (m) are left out of the histogram: a beam's offset from the spin axis skews
  /// their elevation. They are then assigned to the nearest ring centre.
  float min_range = 2.0f;
  int max_rings = 256;
};

struct RingEstimate {
  std::vector<std::uint16_t> ring;  ///< one per point, 0 = lowest elevation
  int count = 0;
  std::string method;  ///< "scan order" or "elevation clusters"
};

RingEstimate estimateRings(const PointCloud& cloud, const RingEstimationOptions& options = {});

/// Renumbers rings by increasing mean elevation so that adjacent indices are adjacent beams; returns the count.
int orderRingsByElevation(const PointCloud& cloud, std::vector<std::uint16_t>& ring);

}  // namespace raves
