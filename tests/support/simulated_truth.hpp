#pragma once
// What the simulator knows and the mapping tests check against: where its movers are, and every sweep's pose.
#include <Eigen/Core>

#include "raves/mapping/local_map.hpp"
#include "raves/mapping/trajectory_error.hpp"
#include "raves/sim/simulation.hpp"

namespace raves::test {

/// Whether a world point at world time t lies on one of the simulated movers (a car's box, a person's cylinder,
/// with a few cm of slack).
bool onSimulatedMover(const sim::SimulatedCase& c, const Eigen::Vector3d& world, double t);

/// Mid-sweep poses of every sweep, estimated against simulated (the simulator gives start and end poses; the
/// motion between them is smooth enough for the constant-velocity midpoint to be exact to a micrometre).
mapping::PoseErrors midSweepErrors(const mapping::LocalMap& map, const sim::SimulatedCase& c);

}  // namespace raves::test
