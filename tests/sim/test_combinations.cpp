// Every scene x LiDAR x camera combination generates a sane case (tiny sizes to stay fast). One test for all
// 48, each failure naming its combination: one process instead of 48 keeps the sanitizer run short.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "raves/sim/simulation.hpp"

namespace raves::sim {
namespace {

struct Combination {
  SceneKind scene;
  bool checkerboard;
  LidarKind lidar;
  CameraKind camera;
};

std::string name(const Combination& k) {
  return sceneKindName(k.scene) + (k.checkerboard ? " with a board" : "") + " + " + lidarKindName(k.lidar) + " + " +
         cameraKindName(k.camera);
}

void checkGenerates(const Combination& k) {
  SimulationOptions o;
  o.scene = k.scene;
  o.checkerboard = k.checkerboard;
  o.lidar = k.lidar;
  o.camera = k.camera;
  o.image_width = 96;
  o.integration_s = 0.03;
  o.seed = 11;
  o.mixed_points = false;  // one ray per firing keeps the 48 cases quick, and so does
  if (lidarModel(k.lidar).spinning) o.azimuth_window_deg = std::array{-60.0, 60.0};  // a third of a revolution
  const SimulatedCase c = simulate(o);

  ASSERT_EQ(c.clouds.size(), 1u);
  const PointCloud& cloud = c.clouds[0];
  cloud.checkConsistent();
  EXPECT_GT(cloud.size(), 500u);
  ASSERT_TRUE(cloud.hasIntensity() && cloud.hasRing() && cloud.hasTime());
  const double sweep = c.lidar.spinning ? c.lidar.sweepSeconds() : o.integration_s;
  std::set<int> rings;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float r = cloud.points[i].norm();
    ASSERT_GE(r, c.lidar.min_range - 0.2);
    ASSERT_LE(r, c.lidar.max_range + 0.2);
    ASSERT_GE(cloud.intensity[i], 0.0f);
    ASSERT_LE(cloud.intensity[i], 255.0f);
    ASSERT_LT(cloud.ring[i], c.lidar.beams);
    ASSERT_GE(cloud.time[i], 0.0);
    ASSERT_LT(cloud.time[i], sweep);
    rings.insert(cloud.ring[i]);
  }
  EXPECT_GT(int(rings.size()), c.lidar.beams / 2);

  EXPECT_EQ(c.image.width, 96);
  EXPECT_EQ(c.image.channels, 3);
  const auto [lo, hi] = std::minmax_element(c.image.data.begin(), c.image.data.end());
  EXPECT_GT(int(*hi) - int(*lo), 60);  // a picture, not a flat field
  EXPECT_EQ(c.checkerboard.has_value(), k.checkerboard);
  EXPECT_TRUE(c.T_camera_lidar.matrix().allFinite());
}

std::vector<Combination> all() {
  std::vector<Combination> out;
  for (auto [scene, board] : {std::pair{SceneKind::Indoor, false}, {SceneKind::Outdoor, false},
                              {SceneKind::SemiStructured, false}, {SceneKind::Indoor, true}})
    for (LidarKind lidar : {LidarKind::LivoxAvia, LidarKind::Vlp16, LidarKind::Hdl64, LidarKind::Os1_128})
      for (CameraKind camera : {CameraKind::Pinhole, CameraKind::Fullframe, CameraKind::Fisheye})
        out.push_back({scene, board, lidar, camera});
  return out;
}

TEST(Combinations, AllGenerate) {
  const std::vector<Combination> combinations = all();
  EXPECT_EQ(combinations.size(), 48u);
  for (const Combination& k : combinations) {
    SCOPED_TRACE(name(k));
    checkGenerates(k);
  }
}

}  // namespace
}  // namespace raves::sim
