// The feature types' disagreement, which widens the reported uncertainty: small where every type agrees with
// the truth, and as large as the pull where one type is biased.
#include <gtest/gtest.h>

#include "raves/calib/edge_pyramid.hpp"
#include "raves/calib/feature_type_spread.hpp"
#include "raves/calib/lidar_edges.hpp"
#include "raves/core/transform.hpp"
#include "simulated_scenes.hpp"

namespace raves {
namespace {

double rotationSpreadDeg(const Vector6d& spread) { return spread.head<3>().norm() * kRadToDeg; }

TEST(FeatureTypeSpread, SmallWhereTheTypesAgree) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  const LidarEdges edges = extractLidarEdges(c.clouds.front());
  ASSERT_GT(edges.depth.size(), 500u);
  ASSERT_GT(edges.intensity.size(), 500u);
  const EdgePyramid pyramid(c.image, *c.camera);
  const Vector6d spread = featureTypeSpread({{edges.groups(), &pyramid}}, c.T_camera_lidar, {}).value();
  std::printf("spread at the truth: %.3f deg, %.2f cm\n", rotationSpreadDeg(spread), 100 * spread.tail<3>().norm());
  EXPECT_LT(rotationSpreadDeg(spread), 0.25);
  EXPECT_LT(spread.tail<3>().norm(), 0.03);
}

// The plane intersections turned 0.8 degrees about the LiDAR origin: alone they fit a pose 0.8 degrees away.
LidarEdges withBiasedPlaneEdges(const PointCloud& cloud) {
  LidarEdges edges = extractLidarEdges(cloud);
  const Eigen::Matrix3f bias = expSO3(Eigen::Vector3d(0.3, 1, -0.2).normalized() * 0.8 * kDegToRad).cast<float>();
  for (auto& p : edges.depth.points) p = bias * p;
  for (auto& d : edges.depth.directions) d = bias * d;
  return edges;
}

TEST(FeatureTypeSpread, ShowsTheBiasOfOneType) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  const LidarEdges edges = withBiasedPlaneEdges(c.clouds.front());
  const EdgePyramid pyramid(c.image, *c.camera);
  const Vector6d spread = featureTypeSpread({{edges.groups(), &pyramid}}, c.T_camera_lidar, {}).value();
  std::printf("spread with the plane edges turned 0.8 deg: %.3f deg, %.2f cm\n", rotationSpreadDeg(spread),
              100 * spread.tail<3>().norm());
  EXPECT_GT(rotationSpreadDeg(spread), 0.4);
}

// Exact point matches refined along with each type hold the pose where they put it: the biased type pulls less.
TEST(FeatureTypeSpread, AnAnchorHoldsThePose) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  const PointCloud& cloud = c.clouds.front();
  const LidarEdges edges = withBiasedPlaneEdges(cloud);
  const EdgePyramid pyramid(c.image, *c.camera);
  FactorSet anchor;
  for (std::size_t i = 0; i < cloud.size() && anchor.points.size() < 200; i += 97) {
    const Eigen::Vector3d p = cloud.points[i].cast<double>();
    const auto pixel = c.camera->project(c.T_camera_lidar * p);
    if (pixel && c.camera->inImage(*pixel)) anchor.points.push_back({p, *pixel, FeatureKind::IntensityPoint, 0});
  }
  ASSERT_GE(anchor.points.size(), 100u);
  const Vector6d loose = featureTypeSpread({{edges.groups(), &pyramid}}, c.T_camera_lidar, {}).value();
  const Vector6d anchored = featureTypeSpread({{edges.groups(), &pyramid}}, c.T_camera_lidar, {}, anchor).value();
  std::printf("spread without / with the anchor: %.3f / %.3f deg\n", rotationSpreadDeg(loose),
              rotationSpreadDeg(anchored));
  EXPECT_LT(rotationSpreadDeg(anchored), 0.5 * rotationSpreadDeg(loose));
}

// With the intensity edges left out, the plane intersections have no second type to be checked against.
TEST(FeatureTypeSpread, OneTypeAloneHasNothingToDisagreeWith) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  const LidarEdges edges = extractLidarEdges(c.clouds.front());
  ASSERT_GT(edges.depth.size(), 500u);
  const EdgePyramid pyramid(c.image, *c.camera);
  const std::vector<EdgeGroup> depth_only{{&edges.depth, FeatureKind::DepthEdge}};
  EXPECT_FALSE(featureTypeSpread({{depth_only, &pyramid}}, c.T_camera_lidar, {}).has_value());
  EXPECT_TRUE(featureTypeSpread({{edges.groups(), &pyramid}}, c.T_camera_lidar, {}).has_value());
}

}  // namespace
}  // namespace raves
