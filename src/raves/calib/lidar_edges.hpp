#pragma once
// The LiDAR side of edge alignment: 3D edge points with directions from the feature extractors, by kind.
#include <vector>

#include "raves/calib/alignment_score.hpp"
#include "raves/calib/refine_edges.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

struct LidarEdges {
  EdgeCloud depth;      ///< plane intersections (depth-continuous edges)
  EdgeCloud ring;       ///< ring-wise depth discontinuities and creases of a spinning sweep (shadow points left out)
  EdgeCloud intensity;  ///< reflectivity edges on continuous surfaces (dense clouds with intensity only)

  /// Every kind in one cloud.
  EdgeCloud all() const;
  /// The edges that judge an alignment: on a spinning sweep its ring edges alone, else all. Plane intersections
  /// fitted to the few rings of a sparse sweep mislead the score: profiled along the optical axis on six real
  /// sweeps (KITTI, nuScenes, OpenCalib, LCE-Calib), theirs peaked 30-60 cm from the true camera centre on five,
  /// the ring edges' within 10 cm of it on five.
  EdgeCloud scoring() const;
  /// The refinement's groups: depth and ring edges as depth-edge factors, intensity edges as line factors.
  std::vector<EdgeGroup> groups() const;
};

/// Edges of a cloud in the LiDAR frame.
LidarEdges extractLidarEdges(const PointCloud& cloud);

}  // namespace raves
