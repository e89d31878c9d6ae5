#pragma once
// Point-to-plane ICP: the rigid transform that puts source points onto the local planes of a PlaneMap,
// by Gauss-Newton on the signed point-to-plane distances with a robust (Geman-McClure) weight, which lets
// points off the map's planes (corners, foliage, what moved) fade out entirely, over a schedule of
// shrinking correspondence distances (coarse capture first, fine alignment last).
#include <Eigen/Geometry>
#include <vector>

#include "raves/mapping/plane_map.hpp"

namespace raves::mapping {

struct IcpOptions {
  std::vector<float> max_distances_m = {1.0f, 0.5f, 0.25f};  ///< one stage each, in order
  int max_iterations = 30;   ///< per stage
  double robust_scale_m = 0.05;  ///< residuals beyond this weigh less and less ...
  /// ... or beyond this fraction of the stage's correspondence distance, when larger: a kernel as narrow as the
  /// fine alignment's would leave a coarse stage nothing to pull with (a sweep started 0.76 m from its place on
  /// a street stayed there, its few surfaces across the road weighing 1e-5).
  double robust_scale_fraction = 0.2;
  double converged_step = 1e-6;  ///< stop a stage when the update (rad and m) is smaller
};

struct IcpResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  std::size_t correspondences = 0;  ///< in the last iteration
  double rms_m = 0;                 ///< point-to-plane RMS of those
  int iterations = 0;               ///< over all stages
  bool ok = false;                  ///< the last iteration still had enough correspondences (30)
};

IcpResult alignPointToPlane(const std::vector<Eigen::Vector3f>& source, const PlaneMap& target,
                            const Eigen::Isometry3d& initial, const IcpOptions& options = {});

}  // namespace raves::mapping
