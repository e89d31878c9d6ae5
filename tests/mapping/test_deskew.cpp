// Sweep phases and deskewing: phases from the per-point time and from the azimuth agree on a simulated
// sweep, and deskewing with the known motion puts every point where the simulator's trajectory says it is.
#include <gtest/gtest.h>

#include "raves/mapping/deskew.hpp"
#include "raves/mapping/sweep_phase.hpp"
#include "raves/sim/simulation.hpp"

namespace raves::mapping {
namespace {

TEST(SweepPhase, FromAzimuthStartsAndEndsBackwards) {
  PointCloud cloud;
  cloud.points = {{-5, 1e-4f, 0}, {0, 5, 0}, {5, 0, 0}, {0, -5, 0}, {-5, -1e-4f, 0}};
  const std::vector<double> phase = sweepPhases(cloud);
  EXPECT_NEAR(phase[0], -0.5, 1e-4);  // just after the start, facing backwards
  EXPECT_NEAR(phase[1], -0.25, 1e-9);  // clockwise from above: left before forwards
  EXPECT_NEAR(phase[2], 0.0, 1e-9);
  EXPECT_NEAR(phase[3], 0.25, 1e-9);
  EXPECT_NEAR(phase[4], 0.5, 1e-4);
}

TEST(SweepPhase, FromTimeRelativeToTheFirstPoint) {
  PointCloud cloud;
  cloud.points.assign(3, Eigen::Vector3f(1, 0, 0));
  cloud.time = {100.02, 100.07, 100.12};
  const std::vector<double> phase = sweepPhases(cloud, SweepTiming{0.1});
  EXPECT_NEAR(phase[0], -0.5, 1e-9);
  EXPECT_NEAR(phase[1], 0.0, 1e-9);
  EXPECT_NEAR(phase[2], 0.5, 1e-9);
}

TEST(SweepTwist, MeanOfTheNeighbouringMotions) {
  Vector6d xi;
  xi << 0.01, -0.02, 0.03, 0.8, 0.1, -0.05;
  std::vector<Eigen::Isometry3d> poses{Eigen::Isometry3d::Identity()};
  for (int k = 0; k < 3; ++k) poses.push_back(poses.back() * expSE3(xi));
  for (std::size_t k = 0; k < poses.size(); ++k) EXPECT_LT((sweepTwist(poses, k) - xi).norm(), 1e-9) << k;
  EXPECT_TRUE(sweepTwist({Eigen::Isometry3d::Identity()}, 0).isZero());
}

class DeskewSimulated : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::SimulationOptions o;
    o.scene = sim::SceneKind::Outdoor;
    o.lidar = sim::LidarKind::Vlp16;
    o.motion = sim::MotionKind::Drive;
    o.image_width = 64;
    o.seed = 11;
    o.noiseFree();
    simulated = new sim::SimulatedCase(sim::simulate(o));
  }
  static void TearDownTestSuite() { delete simulated; }
  static sim::SimulatedCase* simulated;
};
sim::SimulatedCase* DeskewSimulated::simulated = nullptr;

TEST_F(DeskewSimulated, AzimuthGivesTheFiringTimeOfASpinningSweep) {
  const PointCloud& cloud = simulated->clouds[0];
  PointCloud without_time = cloud;
  without_time.time.clear();
  const std::vector<double> from_time = sweepPhases(cloud), from_azimuth = sweepPhases(without_time);
  double worst = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) worst = std::max(worst, std::abs(from_time[i] - from_azimuth[i]));
  EXPECT_LT(worst, 2e-3);  // a column's firings share one time; their azimuths differ by less than a column
}

TEST_F(DeskewSimulated, KnownMotionPutsEveryPointWhereItWasMeasured) {
  const sim::SimulatedCase& c = *simulated;
  const PointCloud& cloud = c.clouds[0];
  const sim::Trajectory trajectory(sim::MotionKind::Drive, c.T_world_lidar.translation().z(), c.options.seed);
  const Eigen::Isometry3d T_ref_world = c.T_world_lidar.inverse();
  // The motion over the sweep and the mid-sweep pose under constant velocity, from the simulated start and end.
  const Vector6d twist = logSE3(c.trajectory[0].T_ref_lidar_start.inverse() * c.trajectory[0].T_ref_lidar_end);
  const Eigen::Isometry3d T_ref_mid = c.trajectory[0].T_ref_lidar_start * expSE3(0.5 * twist);
  const PointCloud corrected = deskew(cloud, sweepPhases(cloud), twist);
  double deskewed = 0, skewed = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d truth = T_ref_world * trajectory.pose(c.trajectory[0].t_start + cloud.time[i]) * cloud.points[i].cast<double>();
    deskewed += (T_ref_mid * corrected.points[i].cast<double>() - truth).norm();
    skewed += (T_ref_mid * cloud.points[i].cast<double>() - truth).norm();
  }
  deskewed /= double(cloud.size());
  skewed /= double(cloud.size());
  EXPECT_LT(deskewed, 0.003);  // metres: what is left is the trajectory's departure from constant velocity
  EXPECT_GT(skewed, 0.1);      // 4-8 m/s over half a revolution
}

}  // namespace
}  // namespace raves::mapping
