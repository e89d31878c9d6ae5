#include "raves/mapping/rig_motion.hpp"

#include "raves/core/transform.hpp"
#include "raves/mapping/voxel_grid.hpp"

namespace raves::mapping {

RigMotion measureRigMotion(const PointCloud& first, const PointCloud& last, const RigMotionOptions& options) {
  const PlaneMap target(voxelDownsample(last.points, options.map_voxel_m), options.planes);
  const IcpResult fit = alignPointToPlane(voxelDownsample(first.points, options.registration_voxel_m), target,
                                          Eigen::Isometry3d::Identity(), options.icp);
  RigMotion motion;
  motion.registered = fit.ok;
  if (!fit.ok) {
    motion.moving = true;
    return motion;
  }
  // ICP gives T_last_first; its inverse is the last sweep in the first one's frame, the same distance and angle.
  motion.translation_m = fit.T_target_source.translation().norm();
  motion.rotation_deg = rotationAngleDeg(fit.T_target_source.rotation());
  motion.moving = motion.translation_m > options.static_translation_m || motion.rotation_deg > options.static_rotation_deg;
  return motion;
}

}  // namespace raves::mapping
