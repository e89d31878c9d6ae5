// Sequences: one cloud per sweep, the image with the middle sweep, a trajectory in the image sweep's frame,
// motion distortion that the per-point times undo, and movers that move between sweeps.
#include <gtest/gtest.h>

#include "raves/sim/simulation.hpp"

namespace raves::sim {
namespace {

SimulationOptions sequence(MotionKind motion) {
  SimulationOptions o;
  o.scene = SceneKind::Outdoor;
  o.lidar = LidarKind::Vlp16;
  o.camera = CameraKind::Pinhole;
  o.image_width = 64;
  o.frames = 3;
  o.motion = motion;
  o.seed = 5;
  o.noiseFree();
  return o;
}

TEST(Sequences, FramesTrajectoryAndImageFrame) {
  const SimulatedCase c = simulate(sequence(MotionKind::Walk));
  ASSERT_EQ(c.clouds.size(), 3u);
  EXPECT_EQ(c.image_frame, 1);
  ASSERT_EQ(c.trajectory.size(), 3u);
  // Time zero (the image) is the middle of the image sweep, whose LiDAR pose is the reference frame.
  EXPECT_NEAR(c.trajectory[1].t_start, -0.05, 1e-12);
  EXPECT_NEAR(c.trajectory[1].t_end, 0.05, 1e-12);
  EXPECT_NEAR(c.trajectory[0].t_end, c.trajectory[1].t_start, 1e-12);
  const double walked = (c.trajectory[2].T_ref_lidar_end.translation() - c.trajectory[0].T_ref_lidar_start.translation()).norm();
  EXPECT_GT(walked, 0.2);  // 0.3 s at ~1.2 m/s
  EXPECT_LT(walked, 0.6);
  EXPECT_LT(c.trajectory[1].T_ref_lidar_start.translation().x(), 0.0);  // walking forwards along +x
}

TEST(Sequences, PerPointTimesUndoTheMotionDistortion) {
  const SimulationOptions o = sequence(MotionKind::Drive);
  const SimulatedCase c = simulate(o);
  const Trajectory trajectory(MotionKind::Drive, c.T_world_lidar.translation().z(), o.seed);
  // Ground points (lowest beam, ahead of the car) lie on z = 0 once each is placed with the pose at its own
  // time; with the sweep-start pose for all of them they do not.
  double deskewed = 0, skewed = 0;
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const PointCloud& cloud = c.clouds[k];
    const Eigen::Isometry3d start = trajectory.pose(c.trajectory[k].t_start);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (cloud.ring[i] != 0 || cloud.points[i].x() < 3 || std::abs(cloud.points[i].y()) > 2) continue;
      const Eigen::Vector3d p = cloud.points[i].cast<double>();
      const Eigen::Vector3d world = trajectory.pose(c.trajectory[k].t_start + cloud.time[i]) * p;
      if (std::abs(world.z()) > 0.05) continue;  // a car or kerb, not the road
      deskewed += std::abs(world.z());
      skewed += (start * p - world).norm();
      ++n;
    }
  }
  ASSERT_GT(n, 50);
  EXPECT_LT(deskewed / n, 0.005);
  EXPECT_GT(skewed / n, 0.1);  // metres: a moving car covers several decimetres in half a sweep
}

TEST(Sequences, MoversMoveBetweenSweeps) {
  SimulationOptions o = sequence(MotionKind::Static);
  o.movers = 4;
  const SimulatedCase with = simulate(o);
  ASSERT_EQ(with.movers.size(), 4u);
  for (const MoverInfo& m : with.movers) EXPECT_GT(m.velocity.norm(), 0.5f);
  // A static rig sees the static world identically in every sweep; only the movers change the clouds.
  EXPECT_NE(with.clouds[0].points, with.clouds[2].points);
  o.movers = 0;
  const SimulatedCase without = simulate(o);
  EXPECT_EQ(without.clouds[0].points, without.clouds[2].points);
}

}  // namespace
}  // namespace raves::sim
