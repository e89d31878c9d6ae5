#pragma once
// Simulated scenes several test programs calibrate on.
#include "raves/sim/simulation.hpp"

namespace raves::test {

/// A furnished room seen by a Livox-like LiDAR accumulated over 2 s, with a random mounting (seed 31).
sim::SimulatedCase denseIndoorScene();

}  // namespace raves::test
