// Full-length local maps (slow under the sanitizers): 10-sweep simulated drives against the simulated
// trajectory, the movers of a drive removed from the map, the real KITTI drive and LCE-Calib's static rig.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "raves/io/point_cloud_io.hpp"
#include "raves/mapping/local_map.hpp"
#include "raves/mapping/static_accumulation.hpp"
#include "raves/mapping/trajectory_error.hpp"
#include "raves/sim/simulation.hpp"
#include "simulated_truth.hpp"
#include "test_support.hpp"

namespace raves::mapping {
namespace {

sim::SimulatedCase drive(sim::LidarKind lidar, std::uint64_t seed, int movers = 0) {
  sim::SimulationOptions o;
  o.scene = sim::SceneKind::Outdoor;
  o.lidar = lidar;
  o.motion = sim::MotionKind::Drive;
  o.frames = 10;
  o.movers = movers;
  o.image_width = 64;
  o.seed = seed;
  return sim::simulate(o);
}

class TenSweepDrive : public ::testing::TestWithParam<sim::LidarKind> {};

TEST_P(TenSweepDrive, TrajectoryWithinTwoCentimetresAndATenthOfADegree) {
  const sim::SimulatedCase c = drive(GetParam(), 101);
  const LocalMap map = buildLocalMap(c.clouds);
  EXPECT_EQ(map.reference_sweep, c.image_frame);
  const PoseErrors e = test::midSweepErrors(map, c);
  EXPECT_LT(e.maxTranslation(), 0.02);
  EXPECT_LT(e.maxRotation(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(Lidars, TenSweepDrive, ::testing::Values(sim::LidarKind::Hdl64, sim::LidarKind::Os1_128),
                         [](const auto& info) { return info.param == sim::LidarKind::Hdl64 ? "hdl64" : "os1_128"; });

TEST(TenSweepDrive, SparseVlp16WithinThreeCentimetresAndAQuarterDegree) {
  const sim::SimulatedCase c = drive(sim::LidarKind::Vlp16, 101);
  const PoseErrors e = test::midSweepErrors(buildLocalMap(c.clouds), c);
  // Measured 2.2 cm and 0.18 deg: sixteen rings pin pitch less well than the denser units (short of the
  // 0.1 deg target; open). 1.3 cm and 0.15 deg when every stage had the fine alignment's narrow kernel, which
  // lost the faster street below.
  EXPECT_LT(e.maxTranslation(), 0.03);
  EXPECT_LT(e.maxRotation(), 0.25);
}

TEST(TenSweepDrive, AStreetDrivenAtSevenMetresASecondIsRegisteredFromRest) {
  // 0.76 m per sweep along a street whose facades say nothing about the driving direction: the first sweep
  // after the reference starts from no motion, and only the few surfaces across the road can pull it there.
  // With the fine alignment's kernel on every stage it stayed 0.7 m short and took the rest of the drive with it
  // (3.6 m off at the end); measured 0.1 cm.
  const sim::SimulatedCase c = drive(sim::LidarKind::Hdl64, 7501, 3);
  const PoseErrors e = test::midSweepErrors(buildLocalMap(c.clouds), c);
  EXPECT_LT(e.maxTranslation(), 0.02);
  EXPECT_LT(e.maxRotation(), 0.1);
}

TEST(TenSweepDrive, MoversAreRemovedFromTheMap) {
  const sim::SimulatedCase c = drive(sim::LidarKind::Hdl64, 102, 6);
  const LocalMap map = buildLocalMap(c.clouds);
  // Mover points in the sweeps, each placed with the simulated pose at its own time.
  const sim::Trajectory trajectory(sim::MotionKind::Drive, c.T_world_lidar.translation().z(), c.options.seed);
  std::size_t in_sweeps = 0;
  for (std::size_t k = 0; k < c.clouds.size(); ++k)
    for (std::size_t i = 0; i < c.clouds[k].size(); ++i) {
      const double t = c.trajectory[k].t_start + c.clouds[k].time[i];
      in_sweeps += test::onSimulatedMover(c, trajectory.pose(t) * c.clouds[k].points[i].cast<double>(), t) ? 1 : 0;
    }
  ASSERT_GT(in_sweeps, 500u);
  // Measured 41% on the release build (20397 of 50326): movers seen in one sweep only keep no opposing vote.
  EXPECT_GT(map.removed, in_sweeps / 3);
  std::size_t total = 0;
  for (const PointCloud& s : c.clouds) total += s.size();
  EXPECT_LT(map.removed, total / 20);  // and little else
}

TEST(RealData, KittiDriveMapsAllTwentySweeps) {
  RAVES_REQUIRE_SHARED_DATA(data);
  std::ifstream in(data / "cases.json");
  const auto cases = nlohmann::json::parse(in)["cases"];
  std::vector<PointCloud> sweeps;
  for (const auto& c : cases)
    if (c["id"] == "kitti-raw-0926-sequence")
      for (const auto& path : c["sequence"]["lidar"]) sweeps.push_back(readPointCloud(data / std::string(path)));
  ASSERT_EQ(sweeps.size(), 20u);
  const LocalMap map = buildLocalMap(sweeps);
  EXPECT_EQ(map.reference_sweep, 10);
  // No ground-truth poses come with the data: check what a 10 Hz drive must look like. The car drives
  // forwards (+x) at a steady speed, so consecutive sweeps are about equally far apart, and every sweep
  // lies on the map's surfaces to a few centimetres.
  std::vector<double> steps;
  for (std::size_t k = 1; k < map.trajectory.size(); ++k)
    steps.push_back((map.trajectory[k].T_map_lidar.translation() - map.trajectory[k - 1].T_map_lidar.translation()).norm());
  const double first = steps.front();
  EXPECT_GT(first, 0.2);
  for (double s : steps) EXPECT_NEAR(s, first, 0.25 * first);
  EXPECT_GT(map.trajectory.back().T_map_lidar.translation().x(), map.trajectory.front().T_map_lidar.translation().x());
  for (std::size_t k = 0; k < map.trajectory.size(); ++k) {
    if (int(k) != map.reference_sweep) {
      EXPECT_LT(map.trajectory[k].rms_m, 0.06) << k;
    }
  }
  EXPECT_GT(map.removed, 0u);  // the cars around the ego move
}

TEST(RealData, LceCalibStaticRigMergesWithoutTheBoard) {
  RAVES_REQUIRE_SHARED_DATA(data);
  std::vector<PointCloud> frames;
  for (int i = 0; i < 9; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "lcecalib_vlp16/raw_pcd/%05d.pcd", i);
    frames.push_back(readPointCloud(data / name));
  }
  const StaticAccumulation merged = accumulateStatic(frames);
  std::size_t total = 0;
  for (const PointCloud& f : frames) total += f.size();
  EXPECT_EQ(merged.cloud.size() + merged.removed, total);
  // The board moves between every pair of frames: each frame loses its board, and the background stays.
  for (std::size_t r : merged.removed_per_scan) EXPECT_GT(r, 50u);
  EXPECT_LT(merged.removed, total / 20);
}

}  // namespace
}  // namespace raves::mapping
