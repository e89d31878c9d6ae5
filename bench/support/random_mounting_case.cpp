#include "random_mounting_case.hpp"

namespace raves::bench {

sim::SimulatedCase randomMountingCase(int seed, sim::LidarKind lidar) {
  const sim::SceneKind scenes[] = {sim::SceneKind::Outdoor, sim::SceneKind::Indoor, sim::SceneKind::SemiStructured};
  sim::SimulationOptions o;
  o.seed = seed;
  o.scene = scenes[seed % 3];
  o.lidar = lidar;
  o.random_extrinsic = true;
  o.integration_s = lidar == sim::LidarKind::LivoxAvia ? 2.0 : 0.1;
  return sim::simulate(o);
}

}  // namespace raves::bench
