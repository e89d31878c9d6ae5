#include "raves/sim/trajectory.hpp"

#include <cmath>
#include <numbers>

#include "raves/core/error.hpp"
#include "raves/core/transform.hpp"
#include "raves/sim/random.hpp"

namespace raves::sim {

MotionKind parseMotionKind(const std::string& name) {
  if (name == "static") return MotionKind::Static;
  if (name == "walk") return MotionKind::Walk;
  if (name == "drive") return MotionKind::Drive;
  throw InputError("--motion", "unknown motion '" + name + "' (static, walk, drive)");
}

std::string motionKindName(MotionKind kind) {
  switch (kind) {
    case MotionKind::Static: return "static";
    case MotionKind::Walk: return "walk";
    case MotionKind::Drive: return "drive";
  }
  return "";
}

Trajectory::Trajectory(MotionKind kind, double rig_height, std::uint64_t seed) : kind_(kind), height_(rig_height) {
  Rng rng(hash64(seed, 0x7a1));
  if (kind == MotionKind::Walk) {
    speed_ = rng.uniform(1.0, 1.4);
    sway_ = rng.uniform(0.02, 0.05);          // metres, lateral, at the step frequency
    wobble_ = rng.uniform(2.0, 4.0) * kDegToRad;  // yaw and pitch amplitude
    frequency_ = rng.uniform(0.8, 1.0);       // strides per second
    phase_ = rng.uniform(0, 2 * std::numbers::pi);
  } else if (kind == MotionKind::Drive) {
    speed_ = rng.uniform(4.0, 8.0);
    yaw_rate_ = rng.uniform(-6.0, 6.0) * kDegToRad;
    wobble_ = rng.uniform(0.3, 0.8) * kDegToRad;
    frequency_ = rng.uniform(0.5, 1.5);
    phase_ = rng.uniform(0, 2 * std::numbers::pi);
  }
}

Eigen::Isometry3d Trajectory::pose(double t) const {
  Eigen::Vector3d position(0, 0, height_);
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  const double w = 2 * std::numbers::pi * frequency_;
  // Oscillations are written as sin(w t + phase) - sin(phase) so that the pose at t = 0 is exactly the origin.
  auto osc = [&](double f, double extra) { return std::sin(f * w * t + phase_ + extra) - std::sin(phase_ + extra); };
  switch (kind_) {
    case MotionKind::Static:
      break;
    case MotionKind::Walk:
      position += Eigen::Vector3d(speed_ * t, sway_ * osc(1, 0), 0.02 * osc(2, 1));
      rpy = Eigen::Vector3d(0.3 * wobble_ * osc(1, 2), 0.5 * wobble_ * osc(2, 3), wobble_ * osc(0.5, 4));
      break;
    case MotionKind::Drive: {
      const double yaw = yaw_rate_ * t;
      // Arc of constant curvature (a straight line when the yaw rate is zero).
      const double x = std::abs(yaw_rate_) < 1e-9 ? speed_ * t : speed_ * std::sin(yaw) / yaw_rate_;
      const double y = std::abs(yaw_rate_) < 1e-9 ? 0.0 : speed_ * (1 - std::cos(yaw)) / yaw_rate_;
      position += Eigen::Vector3d(x, y, 0.01 * osc(1, 0));
      rpy = Eigen::Vector3d(wobble_ * osc(1, 1), 0.5 * wobble_ * osc(1.3, 2), yaw);
      break;
    }
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = fromRollPitchYaw(rpy);
  T.translation() = position;
  return T;
}

}  // namespace raves::sim
