#pragma once
// Whether a rig moved over a stretch of sweeps, from registering its first sweep onto its last: a static rig's
// sweeps share one frame and are accumulated, a moving rig's are built into a local map.
#include "raves/core/point_cloud.hpp"
#include "raves/mapping/plane_map.hpp"
#include "raves/mapping/point_to_plane_icp.hpp"

namespace raves::mapping {

struct RigMotionOptions {
  double static_translation_m = 0.05;  ///< a rig whose last sweep lies at most this far from its first ...
  double static_rotation_deg = 0.5;    ///< ... and turned at most this much stood still
  float registration_voxel_m = 0.25f;  ///< the first sweep's points, one per voxel (as the local map registers)
  float map_voxel_m = 0.2f;            ///< the last sweep's, as the target
  PlaneFitOptions planes;
  IcpOptions icp;
};

struct RigMotion {
  bool moving = false;
  bool registered = false;     ///< the first sweep found the last one's surfaces; when not, the rig moved too far to tell
  double translation_m = 0;    ///< the last sweep's pose in the first one's frame, when registered
  double rotation_deg = 0;
};

/// Registers `first` onto `last` from the identity: a static rig's sweeps align where they are, within the
/// noise; a moving rig's align elsewhere or not at all. A scene that fixes no motion along some direction (a
/// featureless corridor) can make a moving rig look static.
RigMotion measureRigMotion(const PointCloud& first, const PointCloud& last, const RigMotionOptions& options = {});

}  // namespace raves::mapping
