#pragma once
// Correspondences for the point-to-line refinement: each LiDAR edge point, projected with the current
// estimate, is paired with the local line through its nearest image edge pixels (KD-tree), when one lies
// within the search radius and runs the same way as the projected edge.
#include <Eigen/Geometry>
#include <vector>

#include "raves/calib/alignment_score.hpp"
#include "raves/calib/factors.hpp"

namespace raves {

class EdgeIndex;

struct AssociationOptions {
  float radius_px = 8.0f;            ///< search radius around the projected point
  float max_angle_deg = 20.0f;       ///< between the projected edge direction and the image line
  int neighbours = 5;                ///< image edge pixels the local line is fitted through
};

std::vector<LineFactor> associateEdges(const EdgeCloud& edges, FeatureKind kind, const EdgeIndex& image_edges,
                                       const CameraModel& camera, const Eigen::Isometry3d& T_camera_lidar,
                                       const AssociationOptions& options);

}  // namespace raves
