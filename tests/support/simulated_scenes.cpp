#include "simulated_scenes.hpp"

namespace raves::test {

sim::SimulatedCase denseIndoorScene() {
  sim::SimulationOptions o;
  o.seed = 31;
  o.scene = sim::SceneKind::Indoor;
  o.integration_s = 2.0;
  o.random_extrinsic = true;
  return sim::simulate(o);
}

}  // namespace raves::test
