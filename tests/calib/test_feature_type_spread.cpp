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
  const Vector6d spread = featureTypeSpread({{edges.groups(), &pyramid}}, c.T_camera_lidar, {});
  std::printf("spread at the truth: %.3f deg, %.2f cm\n", rotationSpreadDeg(spread), 100 * spread.tail<3>().norm());
  EXPECT_LT(rotationSpreadDeg(spread), 0.25);
  EXPECT_LT(spread.tail<3>().norm(), 0.03);
}

TEST(FeatureTypeSpread, ShowsTheBiasOfOneType) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  LidarEdges edges = extractLidarEdges(c.clouds.front());
  // The plane intersections turned 0.8 degrees about the LiDAR origin: alone they fit a pose 0.8 degrees away.
  const Eigen::Matrix3f bias = expSO3(Eigen::Vector3d(0.3, 1, -0.2).normalized() * 0.8 * kDegToRad).cast<float>();
  for (auto& p : edges.depth.points) p = bias * p;
  for (auto& d : edges.depth.directions) d = bias * d;
  const EdgePyramid pyramid(c.image, *c.camera);
  const Vector6d spread = featureTypeSpread({{edges.groups(), &pyramid}}, c.T_camera_lidar, {});
  std::printf("spread with the plane edges turned 0.8 deg: %.3f deg, %.2f cm\n", rotationSpreadDeg(spread),
              100 * spread.tail<3>().norm());
  EXPECT_GT(rotationSpreadDeg(spread), 0.4);
}

}  // namespace
}  // namespace raves
