#pragma once
// The LiDAR side of edge alignment: 3D edge points with directions from the feature extractors, by kind.
#include "raves/calib/alignment_score.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

struct LidarEdges {
  EdgeCloud depth;      ///< plane intersections and ring-wise depth discontinuities (shadow points left out)
  EdgeCloud intensity;  ///< reflectivity edges on continuous surfaces (dense clouds with intensity only)

  /// Both kinds in one cloud, for scoring.
  EdgeCloud all() const;
};

/// Edges of a cloud in the LiDAR frame.
LidarEdges extractLidarEdges(const PointCloud& cloud);

}  // namespace raves
