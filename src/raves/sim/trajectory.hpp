#pragma once
// Rig motion during a sequence: the LiDAR's pose in the world as a smooth function of time, with time zero
// at the image exposure, where the LiDAR stands at (0, 0, rig_height) heading along world +x.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>

namespace raves::sim {

enum class MotionKind { Static, Walk, Drive };

MotionKind parseMotionKind(const std::string& name);  ///< "static", "walk", "drive"; InputError otherwise
std::string motionKindName(MotionKind kind);

class Trajectory {
 public:
  /// walk: ~1.2 m/s with sway, bob and a few degrees of yaw and pitch oscillation (a hand-held or backpack
  /// rig); drive: 4-8 m/s on a gentle curve (a few degrees of yaw per second) with small body roll.
  Trajectory(MotionKind kind, double rig_height, std::uint64_t seed);

  /// T_world_lidar at time t.
  Eigen::Isometry3d pose(double t) const;
  MotionKind kind() const { return kind_; }

 private:
  MotionKind kind_;
  double height_;
  double speed_ = 0, yaw_rate_ = 0, sway_ = 0, wobble_ = 0, frequency_ = 1, phase_ = 0;
};

}  // namespace raves::sim
