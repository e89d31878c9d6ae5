#pragma once
// Whether a local map's trajectory is one a rig could have driven. A rig's speed changes little within a sweep
// period, so a sweep registered in the wrong place shows as a jump in the motion from one sweep to the next
// (a street map whose first sweep stayed where it started moved 0.08 m in one sweep and 0.76 m in the next).
#include <optional>

#include "raves/mapping/local_map.hpp"

namespace raves::mapping {

struct MotionJump {
  int sweep = 0;                   ///< the later sweep of the two steps compared
  double acceleration_mps2 = 0.0;  ///< change of the mid-sweep velocity over one period
};

/// The largest change of velocity between consecutive steps of the trajectory, as an acceleration; nothing for
/// fewer than three sweeps.
std::optional<MotionJump> largestMotionJump(const LocalMap& map);

/// Accelerations beyond this (3 g) are no car's or hand-held rig's: the registration failed.
constexpr double kImplausibleAccelerationMps2 = 30.0;

}  // namespace raves::mapping
