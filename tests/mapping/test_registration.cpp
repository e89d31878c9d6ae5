// Point-to-plane ICP on a synthetic room, and a short simulated walk mapped end to end: the estimated
// trajectory against the simulated one, the map in the reference sweep's frame.
#include <gtest/gtest.h>

#include <random>

#include "raves/core/error.hpp"
#include "raves/mapping/local_map.hpp"
#include "raves/mapping/point_to_plane_icp.hpp"
#include "raves/mapping/trajectory_error.hpp"
#include "raves/mapping/voxel_grid.hpp"
#include "raves/sim/simulation.hpp"
#include "simulated_truth.hpp"

namespace raves::mapping {
namespace {

// Points on the floor, ceiling and walls of a 10 x 6 x 3 m room with a pillar, which fixes all six degrees of freedom.
std::vector<Eigen::Vector3f> room(std::mt19937& rng, int count) {
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < count; ++i) {
    const float a = u(rng), b = u(rng);
    switch (i % 6) {
      case 0: points.emplace_back(-5 + 10 * a, -3 + 6 * b, 0); break;
      case 1: points.emplace_back(-5 + 10 * a, -3 + 6 * b, 3); break;
      case 2: points.emplace_back(-5, -3 + 6 * a, 3 * b); break;
      case 3: points.emplace_back(5, -3 + 6 * a, 3 * b); break;
      case 4: points.emplace_back(-5 + 10 * a, 3, 3 * b); break;
      default: points.emplace_back(1 + 0.5f * a, -1, 3 * b); break;  // the pillar's face
    }
  }
  return points;
}

TEST(PointToPlaneIcp, RecoversAKnownMotion) {
  std::mt19937 rng(3);
  const PlaneMap target(voxelDownsample(room(rng, 60000), 0.1f));
  EXPECT_GT(target.planeCount(), target.size() * 9 / 10);
  Vector6d xi;
  xi << 0.02, -0.03, 0.08, 0.3, -0.2, 0.1;
  const Eigen::Isometry3d T_target_source = expSE3(xi);
  std::vector<Eigen::Vector3f> source;
  std::normal_distribution<float> noise(0, 0.01f);
  for (const Eigen::Vector3f& p : room(rng, 20000))
    source.push_back(T_target_source.inverse().cast<float>() * p + Eigen::Vector3f(noise(rng), noise(rng), noise(rng)));
  const IcpResult fit = alignPointToPlane(source, target, Eigen::Isometry3d::Identity());
  ASSERT_TRUE(fit.ok);
  const Eigen::Isometry3d error = fit.T_target_source.inverse() * T_target_source;
  EXPECT_LT(error.translation().norm(), 0.002);
  EXPECT_LT(rotationAngleDeg(error.rotation()), 0.02);
  EXPECT_NEAR(fit.rms_m, 0.01, 0.004);  // the noise, once aligned
}

TEST(PointToPlaneIcp, NoOverlapIsNotOk) {
  std::mt19937 rng(4);
  const PlaneMap target(voxelDownsample(room(rng, 20000), 0.1f));
  std::vector<Eigen::Vector3f> far_away;
  for (const Eigen::Vector3f& p : room(rng, 2000)) far_away.push_back(p + Eigen::Vector3f(100, 0, 0));
  EXPECT_FALSE(alignPointToPlane(far_away, target, Eigen::Isometry3d::Identity()).ok);
}

TEST(LocalMap, ShortSimulatedWalk) {
  sim::SimulationOptions o;
  o.scene = sim::SceneKind::Indoor;
  o.lidar = sim::LidarKind::Vlp16;
  o.motion = sim::MotionKind::Walk;
  o.frames = 4;
  o.image_width = 64;
  o.seed = 8;
  const sim::SimulatedCase c = sim::simulate(o);
  const LocalMap map = buildLocalMap(c.clouds);
  EXPECT_EQ(map.reference_sweep, 2);  // floor(4 / 2), the sweep simulate images with
  ASSERT_EQ(map.trajectory.size(), 4u);
  EXPECT_TRUE(map.trajectory[2].T_map_lidar.isApprox(Eigen::Isometry3d::Identity()));
  const PoseErrors e = test::midSweepErrors(map, c);
  // Measured 3.8 cm and 0.34 deg: four sweeps of a swaying walk indoors fall well short of the 10-sweep drives
  // (tests/mapping_slow); an open issue.
  EXPECT_LT(e.maxTranslation(), 0.05);
  EXPECT_LT(e.maxRotation(), 1.0);
  // Where the middle sweeps start and end (the first and the last have a neighbour on one side only), against the
  // simulator's exact poses there: merged under constant acceleration they follow the sway better.
  LocalMapOptions swaying;
  swaying.sway = true;
  const LocalMap swayed = buildLocalMap(c.clouds, swaying);
  const auto endErrors = [&c](const LocalMap& m) {
    std::vector<Eigen::Isometry3d> ends, simulated_ends;
    for (std::size_t k = 1; k + 1 < c.clouds.size(); ++k) {
      ends.insert(ends.end(), {m.trajectory[k].start(), m.trajectory[k].end()});
      simulated_ends.insert(simulated_ends.end(), {c.trajectory[k].T_ref_lidar_start, c.trajectory[k].T_ref_lidar_end});
    }
    return poseErrors(ends, simulated_ends);
  };
  const PoseErrors velocity_ends = endErrors(map), sway_ends = endErrors(swayed);
  std::printf("middle sweeps' ends at most %.2f cm / %.3f deg off, %.2f cm / %.3f deg with --sway\n",
              100 * velocity_ends.maxTranslation(), velocity_ends.maxRotation(), 100 * sway_ends.maxTranslation(),
              sway_ends.maxRotation());
  // Measured 2.4 cm / 0.31 deg and 2.0 cm / 0.18 deg.
  EXPECT_LT(sway_ends.maxRotation(), 0.75 * velocity_ends.maxRotation());
  EXPECT_LT(sway_ends.maxTranslation(), 0.03);
  EXPECT_TRUE(swayed.trajectory[0].acceleration.isZero());  // no neighbour before it
  EXPECT_FALSE(swayed.trajectory[1].acceleration.isZero());
  EXPECT_TRUE(map.trajectory[1].acceleration.isZero());
  EXPECT_FALSE(map.cloud.hasTime());
  EXPECT_TRUE(map.cloud.hasIntensity());
  std::size_t points = 0;
  for (const PointCloud& s : c.clouds) points += s.size();
  EXPECT_EQ(map.cloud.size() + map.removed, points);
}

TEST(LocalMap, RejectsAReferenceSweepOutOfRange) {
  std::vector<PointCloud> sweeps(2);
  sweeps[0].points = sweeps[1].points = {Eigen::Vector3f(1, 0, 0)};
  LocalMapOptions options;
  options.reference_sweep = 2;
  EXPECT_THROW(buildLocalMap(sweeps, options), InputError);
  EXPECT_THROW(buildLocalMap({}, {}), InputError);
}

// A vehicle frame's sweeps are mapped from their LiDAR and the map put back: every sweep's points, moved into the
// vehicle frame, must land where they did, at the sweep's start and end (its twist and acceleration) as at its middle.
TEST(LocalMap, ShiftedMapKeepsEveryPointWhereItWas) {
  LocalMap map;
  map.cloud.points = {Eigen::Vector3f(1, 2, 3)};
  SweepMotion motion;
  motion.T_map_lidar = expSE3((Vector6d() << 0.1, -0.2, 0.3, 1.0, 0.5, -0.2).finished());
  motion.twist << 0.02, -0.01, 0.05, 0.8, 0.1, 0.0;
  motion.acceleration << -0.004, 0.002, 0.01, 0.05, -0.02, 0.0;
  map.trajectory = {motion};
  const Eigen::Vector3d offset(1.2, -0.4, 1.8), p(4.0, -3.0, 0.5);  // p: a point in the LiDAR's frame
  const LocalMap moved = shifted(map, offset);
  const SweepMotion& m = moved.trajectory.front();
  EXPECT_LT((m.T_map_lidar * (p + offset) - (motion.T_map_lidar * p + offset)).norm(), 1e-9);
  EXPECT_LT((m.start() * (p + offset) - (motion.start() * p + offset)).norm(), 1e-9);
  EXPECT_LT((m.end() * (p + offset) - (motion.end() * p + offset)).norm(), 1e-9);
  EXPECT_LT((moved.cloud.points.front().cast<double>() - (Eigen::Vector3d(1, 2, 3) + offset)).norm(), 1e-6);
}

}  // namespace
}  // namespace raves::mapping
