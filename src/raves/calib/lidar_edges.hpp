#pragma once
// The LiDAR side of edge alignment: 3D edge points with directions from the feature extractors.
#include "raves/calib/alignment_score.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

/// Depth-discontinuity and plane-intersection edges of a cloud in the LiDAR frame (shadow points left out).
EdgeCloud extractLidarEdges(const PointCloud& cloud);

}  // namespace raves
