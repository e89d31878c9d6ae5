// The same options and seed give the same case, bit for bit, on any number of threads; another seed gives
// another case.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "raves/sim/case_writer.hpp"
#include "raves/sim/simulation.hpp"

namespace raves::sim {
namespace {

SimulationOptions smallCase(std::uint64_t seed) {
  SimulationOptions o;
  o.scene = SceneKind::Outdoor;
  o.lidar = LidarKind::LivoxAvia;
  o.integration_s = 0.03;  // 7200 firings, each with its footprint rays
  o.camera = CameraKind::Pinhole;
  o.image_width = 160;
  o.seed = seed;
  o.movers = 2;
  return o;
}

bool sameClouds(const SimulatedCase& a, const SimulatedCase& b) {
  if (a.clouds.size() != b.clouds.size()) return false;
  for (std::size_t k = 0; k < a.clouds.size(); ++k) {
    const PointCloud &x = a.clouds[k], &y = b.clouds[k];
    if (x.points != y.points || x.intensity != y.intensity || x.ring != y.ring || x.time != y.time) return false;
  }
  return true;
}

TEST(Determinism, SameSeedSameCase) {
  const SimulatedCase a = simulate(smallCase(7)), b = simulate(smallCase(7));
  EXPECT_TRUE(sameClouds(a, b));
  EXPECT_EQ(a.image.data, b.image.data);
  EXPECT_EQ(manifestJson(a), manifestJson(b));
  EXPECT_TRUE(a.T_camera_lidar.isApprox(b.T_camera_lidar, 0.0));
}

TEST(Determinism, SameBytesOnOneThreadAndOnMany) {
  SimulationOptions o = smallCase(9);
  o.scene = SceneKind::Indoor;  // lamps: several shadow rays per pixel
  const SimulatedCase many = simulate(o);
  const SimulatedCase one = [&] {
    const tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    return simulate(o);
  }();
  EXPECT_TRUE(sameClouds(one, many));
  EXPECT_EQ(one.image.data, many.image.data);
}

TEST(Determinism, OtherSeedOtherCase) {
  const SimulatedCase a = simulate(smallCase(7)), b = simulate(smallCase(8));
  EXPECT_FALSE(sameClouds(a, b));
  EXPECT_NE(a.image.data, b.image.data);
  EXPECT_NE(a.primitive_count + a.clouds[0].size(), b.primitive_count + b.clouds[0].size());
}

TEST(Determinism, RandomMountingDependsOnlyOnTheSeed) {
  SimulationOptions o = smallCase(3);
  o.random_extrinsic = true;
  const SimulatedCase a = simulate(o), b = simulate(o);
  EXPECT_TRUE(a.T_camera_lidar.isApprox(b.T_camera_lidar, 0.0));
  EXPECT_TRUE(sameClouds(a, b));
}

}  // namespace
}  // namespace raves::sim
