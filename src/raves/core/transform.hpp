#pragma once
// Rigid transforms. Naming rule used everywhere: T_a_b maps points from frame b into frame a,
// so T_camera_lidar * p_lidar = p_camera. Perturbations are applied on the left, T <- exp(d) * T,
// with the 6-vector d = [rotation (so(3)), translation].
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace raves {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// The skew-symmetric matrix [v]x with [v]x w = v x w.
Eigen::Matrix3d hat(const Eigen::Vector3d& v);

Eigen::Matrix3d expSO3(const Eigen::Vector3d& omega);
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);

/// SE(3) exponential of [omega, upsilon] (rotation first), with the exact left Jacobian for translation.
Eigen::Isometry3d expSE3(const Vector6d& xi);
Vector6d logSE3(const Eigen::Isometry3d& T);

/// T <- exp(delta) * T: the update every optimiser and Jacobian in raves uses.
Eigen::Isometry3d perturbLeft(const Eigen::Isometry3d& T, const Vector6d& delta);

Eigen::Isometry3d fromMatrix(const Eigen::Matrix4d& M);  ///< re-orthonormalises the rotation block
Eigen::Isometry3d fromTranslationQuaternion(const Eigen::Vector3d& t, const Eigen::Quaterniond& q);

/// Quaternion as (x, y, z, w), the order ROS messages and tf use.
Eigen::Vector4d quaternionXYZW(const Eigen::Matrix3d& R);
/// Quaternion as (w, x, y, z), the order Eigen's constructor and many papers use.
Eigen::Vector4d quaternionWXYZ(const Eigen::Matrix3d& R);

/// Roll, pitch, yaw (radians) with R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R);
Eigen::Matrix3d fromRollPitchYaw(const Eigen::Vector3d& rpy);

/// Rotation angle of R in degrees (the geodesic distance to the identity).
double rotationAngleDeg(const Eigen::Matrix3d& R);

constexpr double kDegToRad = 0.017453292519943295;
constexpr double kRadToDeg = 57.29577951308232;

}  // namespace raves
