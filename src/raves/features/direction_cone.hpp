#pragma once
// Where a cloud lies as seen from the LiDAR origin: the mean of its points' directions and how far they spread
// from it. A solid-state LiDAR's cloud fills one narrow cone; a spinning sweep's spreads all around.
#include <Eigen/Core>
#include <cstddef>

#include "raves/core/point_cloud.hpp"

namespace raves {

struct DirectionCone {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< the points' mean direction
  double half_angle_rad = 0.0;  ///< the quantile asked for of the angle between a point and the axis (pi: no axis)
  std::size_t points = 0;       ///< points with a direction (finite, not at the origin)
};

/// The cone of `cloud`'s directions; the angles are measured on every `stride`-th point (0: every point), the axis
/// on all.
DirectionCone directionCone(const PointCloud& cloud, double quantile, std::size_t stride);

}  // namespace raves
