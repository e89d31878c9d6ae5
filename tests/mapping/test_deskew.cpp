// Sweep phases and deskewing: phases from the per-point time and from the azimuth agree on a simulated
// sweep, deskewing with the known motion puts every point where the simulator's trajectory says it is, and a
// walk's swaying sweep is followed better under constant acceleration than under constant velocity.
#include <gtest/gtest.h>

#include <cstdio>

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

TEST(SweepAcceleration, PassesThroughBothNeighbours) {
  Vector6d v, a;
  v << 0.01, -0.02, 0.03, 0.8, 0.1, -0.05;
  a << -0.004, 0.003, 0.001, 0.05, -0.02, 0.01;
  const Eigen::Isometry3d mid = expSE3((Vector6d() << 0.2, 0.1, -0.3, 4.0, -1.0, 0.5).finished());
  const std::vector<Eigen::Isometry3d> poses{mid * expSE3(-v + a), mid, mid * expSE3(v + a)};
  EXPECT_LT((sweepTwist(poses, 1) - v).norm(), 1e-9);
  EXPECT_LT((sweepAcceleration(poses, 1) - a).norm(), 1e-9);
  EXPECT_TRUE(sweepAcceleration(poses, 0).isZero());
  EXPECT_TRUE(sweepAcceleration(poses, 2).isZero());
}

// What the deskewing with the mid-sweep poses of a sweep and of its neighbours leaves, in metres per point (mean),
// against where the simulator's trajectory puts each point.
double deskewError(const sim::SimulatedCase& c, bool with_acceleration) {
  const PointCloud& cloud = c.clouds[0];
  const sim::Trajectory trajectory(c.options.motion, c.T_world_lidar.translation().z(), c.options.seed);
  const Eigen::Isometry3d T_ref_world = c.T_world_lidar.inverse();
  const double start = c.trajectory[0].t_start, period = c.trajectory[0].t_end - start, mid = start + 0.5 * period;
  std::vector<Eigen::Isometry3d> poses;
  for (const double t : {mid - period, mid, mid + period}) poses.push_back(T_ref_world * trajectory.pose(t));
  const Vector6d acceleration = with_acceleration ? sweepAcceleration(poses, 1) : Vector6d::Zero();
  const PointCloud corrected = deskew(cloud, sweepPhases(cloud), sweepTwist(poses, 1), acceleration);
  double error = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d truth = T_ref_world * trajectory.pose(start + cloud.time[i]) * cloud.points[i].cast<double>();
    error += (poses[1] * corrected.points[i].cast<double>() - truth).norm();
  }
  return error / double(cloud.size());
}

TEST(DeskewWalk, ConstantAccelerationFollowsAHandHeldRigsSway) {
  sim::SimulationOptions o;
  o.scene = sim::SceneKind::Indoor;
  o.lidar = sim::LidarKind::Vlp16;
  o.motion = sim::MotionKind::Walk;
  o.image_width = 64;
  o.seed = 23;
  o.noiseFree();
  const sim::SimulatedCase c = sim::simulate(o);
  const double constant_velocity = deskewError(c, false), constant_acceleration = deskewError(c, true);
  std::printf("mean point error: constant velocity %.2f mm, constant acceleration %.2f mm\n", 1e3 * constant_velocity,
              1e3 * constant_acceleration);
  EXPECT_LT(constant_acceleration, 0.6 * constant_velocity);  // measured: 2.4 mm -> 1.1 mm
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
