#pragma once
// The simulated case the diagnosis programs share per seed: scenes in turn (outdoor, indoor, semi-structured),
// a random mounting, a 2 s accumulation for the Livox-like LiDAR and one sweep for spinning ones.
#include "raves/sim/simulation.hpp"

namespace raves::bench {

sim::SimulatedCase randomMountingCase(int seed, sim::LidarKind lidar);

}  // namespace raves::bench
