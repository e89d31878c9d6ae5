#pragma once
// Motion compensation of one sweep under constant velocity: each point is moved from the LiDAR frame at its
// own measurement time into the LiDAR frame at mid-sweep.
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/core/transform.hpp"

namespace raves::mapping {

/// `twist` is the body-frame motion over one sweep period, [rotation, translation], and `acceleration` its
/// change, so that the pose at phase s is T_mid * exp(s * twist + s^2 * acceleration); `phases` as
/// sweepPhases(). Channels are kept.
PointCloud deskew(const PointCloud& cloud, const std::vector<double>& phases, const Vector6d& twist,
                  const Vector6d& acceleration = Vector6d::Zero());

/// The motion over one sweep period around sweep k from the mid-sweep poses of its neighbours (the mean of
/// the motions into and out of it; one-sided at the ends; zero for a single sweep).
Vector6d sweepTwist(const std::vector<Eigen::Isometry3d>& T_map_mid, std::size_t k);

/// How that motion changes around sweep k: half the difference of the motions out of and into it, so that
/// T_mid exp(s twist + s^2 acceleration) passes through both neighbours' mid-sweep poses (s = -1, 1). A hand-held
/// rig's sway turns it back and forth within a few sweeps: under constant velocity, a walk's sweeps ended 0.16-0.31
/// deg (mean) from their simulated poses. Zero without a neighbour on each side.
Vector6d sweepAcceleration(const std::vector<Eigen::Isometry3d>& T_map_mid, std::size_t k);

}  // namespace raves::mapping
