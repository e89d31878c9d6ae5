#include "raves/sim/scene.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace raves::sim {

void primitiveBounds(const Primitive& p, Eigen::Vector3f& lo, Eigen::Vector3f& hi) {
  Eigen::Vector3f half = p.size;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  switch (p.shape) {
    case Shape::Quad:
      half.z() = 0.0f;
      break;
    case Shape::Box:
    case Shape::Ellipsoid:
      break;
    case Shape::Cylinder:
      half = Eigen::Vector3f(p.size.x(), p.size.x(), 0.5f * p.size.z());
      centre.z() = 0.5f * p.size.z();
      break;
  }
  // The box of a rotated box: |R| times the half extents.
  const Eigen::Vector3f extent = p.rotation.cwiseAbs() * half + Eigen::Vector3f::Constant(1e-4f);
  const Eigen::Vector3f c = p.position + p.rotation * centre;
  lo = c - extent;
  hi = c + extent;
}

Eigen::Matrix3f yawRotation(float yaw) { return Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix(); }

Eigen::Matrix3f frameWithZ(const Eigen::Vector3f& axis, const Eigen::Vector3f& hint) {
  const Eigen::Vector3f z = axis.normalized();
  Eigen::Vector3f x = hint - hint.dot(z) * z;
  if (x.norm() < 1e-4f) x = z.unitOrthogonal();
  x.normalize();
  Eigen::Matrix3f R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace raves::sim
