#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "raves/core/transform.hpp"
#include "raves/matching/guided_matching.hpp"
#include "raves/sim/simulation.hpp"

using namespace raves;

namespace {

double rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return rotationAngleDeg(a.linear().transpose() * b.linear());
}

double centreErrorM(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.inverse().translation() - b.inverse().translation()).norm();
}

sim::SimulatedCase denseScan(sim::SceneKind scene) {
  sim::SimulationOptions o;
  o.scene = scene;
  o.lidar = sim::LidarKind::LivoxAvia;
  o.integration_s = 2.0;
  o.random_extrinsic = true;
  o.seed = 501;
  return sim::simulate(o);
}

// The truth turned by `degrees` about a fixed axis and its camera centre moved by `metres`.
Eigen::Isometry3d offTruth(const Eigen::Isometry3d& truth, double degrees, double metres) {
  Vector6d delta;
  delta << Eigen::Vector3d(1, -2, 1).normalized() * degrees * kDegToRad, Eigen::Vector3d(-1, 1, 2).normalized() * metres;
  return perturbLeft(truth, delta);
}

}  // namespace

// Indoors, where near structure makes the matches tell the camera centre apart.
TEST(GuidedMatching, PullsAPoseADegreeAndDecimetresOffBackToTheTruth) {
  const sim::SimulatedCase c = denseScan(sim::SceneKind::Indoor);
  const PointCloud& cloud = c.clouds[c.image_frame];
  const Eigen::Isometry3d start = offTruth(c.T_camera_lidar, 1.0, 0.15);
  const auto guided = guidedPose({{&cloud, &c.image}}, *c.camera, start);
  ASSERT_TRUE(guided.has_value());
  EXPECT_GE(guided->rounds, 2);
  EXPECT_LT(rotationErrorDeg(guided->T_camera_lidar, c.T_camera_lidar), 0.2);
  EXPECT_LT(centreErrorM(guided->T_camera_lidar, c.T_camera_lidar), 0.03);
  // The inliers are real correspondences: under the ground truth most reproject within a few pixels of their match,
  // and the typical one within a pixel (peaks are located between pixels, and each match follows its own point).
  ASSERT_GE(guided->inliers.size(), 10u);
  std::vector<double> distances;
  for (const LiftedMatch& m : guided->inliers) {
    EXPECT_EQ(m.view, 0);
    const auto pixel = c.camera->project(c.T_camera_lidar * m.p_lidar);
    distances.push_back(pixel ? (*pixel - m.q_image).norm() : 1e9);
  }
  const auto close = std::count_if(distances.begin(), distances.end(), [](double d) { return d < 4.0; });
  EXPECT_GE(close, long(0.8 * distances.size()));
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  EXPECT_LT(distances[distances.size() / 2], 1.0);
}

// Where the search leaves a dense scan a few degrees and decimetres off, the first, widest round reaches it
// (measured on this street from three such starts: 3 of 3 within 0.04 deg / 1.7 cm; 1 of 3 when 40 px was the widest).
TEST(GuidedMatching, PullsAPoseThreeDegreesAndHalfAMetreOffBackToTheTruth) {
  const sim::SimulatedCase c = denseScan(sim::SceneKind::Outdoor);
  const PointCloud& cloud = c.clouds[c.image_frame];
  const auto guided = guidedPose({{&cloud, &c.image}}, *c.camera, offTruth(c.T_camera_lidar, 3.0, 0.5));
  ASSERT_TRUE(guided.has_value());
  std::printf("from 3 deg / 50 cm: %.3f deg, %.1f cm\n", rotationErrorDeg(guided->T_camera_lidar, c.T_camera_lidar),
              100 * centreErrorM(guided->T_camera_lidar, c.T_camera_lidar));
  EXPECT_LT(rotationErrorDeg(guided->T_camera_lidar, c.T_camera_lidar), 0.2);
  EXPECT_LT(centreErrorM(guided->T_camera_lidar, c.T_camera_lidar), 0.03);
}

TEST(GuidedMatching, MatchesEveryPairOfARig) {
  const sim::SimulatedCase c = denseScan(sim::SceneKind::Outdoor);
  const PointCloud& cloud = c.clouds[c.image_frame];
  const auto guided = guidedPose({{&cloud, &c.image}, {&cloud, &c.image}}, *c.camera,
                                 offTruth(c.T_camera_lidar, 0.5, 0.05));
  ASSERT_TRUE(guided.has_value());
  int from_second = 0;
  for (const LiftedMatch& m : guided->inliers) from_second += m.view == 1;
  EXPECT_GT(from_second, 0);
  EXPECT_LT(from_second, int(guided->inliers.size()));
}

TEST(GuidedMatching, AFeaturelessSceneGivesNoPose) {
  const PinholeCamera camera(320, 240, 250, 250, 160, 120);
  PointCloud wall;
  for (float y = -5; y < 5; y += 0.05f)
    for (float z = -3; z < 3; z += 0.05f) wall.points.emplace_back(8.0f, y, z);
  wall.intensity.assign(wall.size(), 0.4f);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;  // LiDAR x forward -> camera z forward
  const ImageU8 flat(320, 240, 3, 100);
  EXPECT_FALSE(guidedPose({{&wall, &flat}}, camera, T).has_value());
}
