#pragma once
// Motion compensation of one sweep under constant velocity: each point is moved from the LiDAR frame at its
// own measurement time into the LiDAR frame at mid-sweep.
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/core/transform.hpp"

namespace raves::mapping {

/// `twist` is the body-frame motion over one sweep period, [rotation, translation], so that the pose at phase
/// s is T_mid * exp(s * twist); `phases` as sweepPhases(). Channels are kept.
PointCloud deskew(const PointCloud& cloud, const std::vector<double>& phases, const Vector6d& twist);

/// The motion over one sweep period around sweep k from the mid-sweep poses of its neighbours (the mean of
/// the motions into and out of it; one-sided at the ends; zero for a single sweep).
Vector6d sweepTwist(const std::vector<Eigen::Isometry3d>& T_map_mid, std::size_t k);

}  // namespace raves::mapping
