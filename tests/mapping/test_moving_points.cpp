// Moving-point removal: a box carried across a wall between scans is dropped from the merged cloud, the
// wall (also where the box hid it in one scan) is kept; and on a simulated static rig with people and cars
// walking and driving by, the removed points are the movers'.
#include <gtest/gtest.h>

#include "raves/mapping/static_accumulation.hpp"
#include "raves/sim/simulation.hpp"
#include "simulated_truth.hpp"

namespace raves::mapping {
namespace {

// A scan from the origin of a wall at x = 10 with a 1 m box face at x = 5 centred at lateral offset `box_y`;
// returns the cloud and marks which points are on the box.
PointCloud wallWithBox(float box_y, std::vector<bool>& on_box) {
  PointCloud cloud;
  for (float y = -4; y <= 4; y += 0.05f)
    for (float z = -1; z <= 1; z += 0.05f) {
      const Eigen::Vector3f wall(10, y, z);
      const Eigen::Vector3f at_box = wall * 0.5f;  // the same ray at x = 5
      const bool hit = std::abs(at_box.y() - box_y) < 0.5f && std::abs(at_box.z()) < 0.5f;
      cloud.points.push_back(hit ? at_box : wall);
      cloud.intensity.push_back(hit ? 1.0f : 0.0f);
      on_box.push_back(hit);
    }
  return cloud;
}

TEST(StaticAccumulation, BoxCarriedAcrossAWallIsRemoved) {
  std::vector<PointCloud> scans;
  std::size_t box_points = 0, wall_points = 0;
  for (float y : {-1.2f, 0.0f, 1.2f}) {
    std::vector<bool> on_box;
    scans.push_back(wallWithBox(y, on_box));
    for (bool b : on_box) (b ? box_points : wall_points) += 1;
  }
  const StaticAccumulation merged = accumulateStatic(scans);
  std::size_t box_kept = 0, wall_kept = 0;
  for (float i : merged.cloud.intensity) (i > 0 ? box_kept : wall_kept) += 1;
  EXPECT_EQ(box_kept, 0u);
  EXPECT_EQ(wall_kept, wall_points);
  EXPECT_EQ(merged.removed, box_points);
  EXPECT_EQ(merged.removed_per_scan.size(), 3u);
  EXPECT_EQ(merged.removed_per_scan[0] + merged.removed_per_scan[1] + merged.removed_per_scan[2], merged.removed);
}

TEST(StaticAccumulation, OneScanIsKeptWhole) {
  std::vector<bool> on_box;
  const std::vector<PointCloud> scans{wallWithBox(0, on_box)};
  const StaticAccumulation merged = accumulateStatic(scans);
  EXPECT_EQ(merged.removed, 0u);
  EXPECT_EQ(merged.cloud.size(), scans[0].size());
}

TEST(StaticAccumulation, SimulatedPeopleAndCarsPassingAStaticRig) {
  sim::SimulationOptions o;
  o.scene = sim::SceneKind::Outdoor;
  o.lidar = sim::LidarKind::Vlp16;
  o.frames = 5;
  o.movers = 6;
  o.image_width = 64;
  o.seed = 21;
  const sim::SimulatedCase c = sim::simulate(o);
  std::size_t mover_points = 0, static_points = 0, mover_removed = 0, static_removed = 0;
  std::vector<PlacedScan> placed;
  for (const PointCloud& cloud : c.clouds) placed.push_back({&cloud.points, Eigen::Isometry3d::Identity()});
  const MovingPointVote vote = voteMovingPoints(placed);
  for (std::size_t k = 0; k < c.clouds.size(); ++k)
    for (std::size_t i = 0; i < c.clouds[k].size(); ++i) {
      const Eigen::Vector3d world = c.T_world_lidar * c.clouds[k].points[i].cast<double>();
      const bool mover = test::onSimulatedMover(c, world, c.trajectory[k].t_start + c.clouds[k].time[i]);
      (mover ? mover_points : static_points) += 1;
      if (vote.moving[k][i]) (mover ? mover_removed : static_removed) += 1;
    }
  ASSERT_GT(mover_points, 200u);
  // Measured 32 %: a sparse 16-beam scan rarely has a beam through the same spot in another scan (open issue).
  EXPECT_GT(double(mover_removed) / double(mover_points), 0.3);
  EXPECT_LT(double(static_removed) / double(static_points), 0.005);
  EXPECT_EQ(vote.removed, mover_removed + static_removed);
}

}  // namespace
}  // namespace raves::mapping
