#include "raves/eval/pose_error.hpp"

#include "raves/core/transform.hpp"

namespace raves {

PoseError poseError(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  const Eigen::Matrix3d dR = estimate.rotation() * truth.rotation().transpose();
  PoseError e;
  e.rotation_deg = rotationAngleDeg(dR);
  e.rotation_rpy_deg = rollPitchYaw(dR) * kRadToDeg;
  e.translation_xyz_m = estimate.translation() - truth.translation();
  e.translation_m = e.translation_xyz_m.norm();
  return e;
}

}  // namespace raves
