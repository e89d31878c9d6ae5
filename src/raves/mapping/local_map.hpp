#pragma once
// A local map from consecutive sweeps of a moving spinning LiDAR (the paper's III-B): each sweep is deskewed
// under constant velocity, registered scan-to-map by point-to-plane ICP in order of distance from the reference
// sweep, and the registered sweeps are merged in the reference sweep's frame, without the points of moving
// objects. Registration and deskewing alternate over a few passes, each pass deskewing with the velocities of
// the previous one.
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/core/transform.hpp"
#include "raves/mapping/moving_points.hpp"
#include "raves/mapping/plane_map.hpp"
#include "raves/mapping/point_to_plane_icp.hpp"
#include "raves/mapping/sweep_phase.hpp"

namespace raves::mapping {

struct LocalMapOptions {
  std::optional<int> reference_sweep;  ///< the map's frame; default floor(count / 2), as `simulate` images
  SweepTiming timing;
  bool deskew = true;
  /// Merge the sweeps deskewed under constant acceleration, through their neighbours' mid-sweep poses, for a
  /// hand-held rig's sway (registration stays at constant velocity; see estimateMotions in local_map.cpp).
  bool sway = false;
  int passes = 2;
  float registration_voxel_m = 0.25f;  ///< source points of each registration, one per voxel
  float map_voxel_m = 0.2f;            ///< registration target, one point per voxel
  bool remove_moving = true;
  PlaneFitOptions planes;
  IcpOptions icp;
  MovingPointOptions moving;
  std::function<void(const std::string& stage, double fraction)> progress;
};

/// One sweep's estimated motion, in the map frame (the reference sweep's LiDAR frame at its mid-sweep).
struct SweepMotion {
  Eigen::Isometry3d T_map_lidar = Eigen::Isometry3d::Identity();  ///< at mid-sweep
  Vector6d twist = Vector6d::Zero();  ///< body-frame motion over one sweep period (see deskew.hpp)
  Vector6d acceleration = Vector6d::Zero();  ///< its change (deskew.hpp); zero unless merged with `sway`
  double rms_m = 0;                   ///< point-to-plane RMS of its registration (0 for the reference)
  std::size_t correspondences = 0;
  std::size_t removed = 0;            ///< its points dropped as moving
  Eigen::Isometry3d start() const { return T_map_lidar * expSE3(-0.5 * twist + 0.25 * acceleration); }
  Eigen::Isometry3d end() const { return T_map_lidar * expSE3(0.5 * twist + 0.25 * acceleration); }
};

struct LocalMap {
  PointCloud cloud;  ///< map frame; intensity and ring where every sweep has them, no time
  std::vector<SweepMotion> trajectory;
  int reference_sweep = 0;
  double period_s = 0.1;
  std::size_t removed = 0;
};

/// Throws InputError for no sweeps or a reference sweep out of range, and when a sweep fails to register.
LocalMap buildLocalMap(const std::vector<PointCloud>& sweeps, const LocalMapOptions& options = {});

/// The map and its trajectory in a frame whose origin is `offset` behind the map's: built from sweeps moved by
/// -offset (a vehicle frame's clouds moved to their LiDAR), put back in their frame. Every pose is conjugated,
/// so each sweep's points in the shifted frame land where they did.
LocalMap shifted(LocalMap map, const Eigen::Vector3d& offset);

}  // namespace raves::mapping
