// The cone of a cloud's directions: its axis and the quantile of the points' angles from it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "raves/core/transform.hpp"
#include "raves/features/direction_cone.hpp"

namespace raves {
namespace {

// Points at `range` metres on rings 1, 2, ..., `rings` degrees from `axis`, 36 azimuths each.
PointCloud ringsAbout(const Eigen::Vector3d& axis, int rings, double range) {
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  PointCloud cloud;
  for (int ring = 1; ring <= rings; ++ring)
    for (int k = 0; k < 36; ++k) {
      const double off = ring * kDegToRad, azimuth = k * 10.0 * kDegToRad;
      const Eigen::Vector3d d = std::cos(off) * axis + std::sin(off) * (std::cos(azimuth) * u + std::sin(azimuth) * v);
      cloud.points.push_back((range * d).cast<float>());
    }
  return cloud;
}

TEST(DirectionCone, ItsAxisIsTheMeanDirectionAndItsHalfAngleTheQuantileAsked) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  PointCloud cloud = ringsAbout(axis, 40, 7.0);
  // Points with no direction count nowhere.
  cloud.points.emplace_back(0.f, 0.f, 0.f);
  cloud.points.emplace_back(std::numeric_limits<float>::quiet_NaN(), 1.f, 1.f);
  const DirectionCone cone = directionCone(cloud, 0.5, 1);
  EXPECT_EQ(cone.points, 40u * 36u);
  EXPECT_LT(std::acos(std::clamp(cone.axis.dot(axis), -1.0, 1.0)) / kDegToRad, 1e-4);
  // 1440 angles, the quantile's index floor(0.5 * 1439) = 719: the 20th ring's (720 points on rings 1-20).
  EXPECT_NEAR(cone.half_angle_rad / kDegToRad, 20.0, 1e-4);
  EXPECT_NEAR(directionCone(cloud, 1.0, 1).half_angle_rad / kDegToRad, 40.0, 1e-4);
  // Every 36th point: one per ring, the quantile still halfway out.
  EXPECT_NEAR(directionCone(cloud, 0.5, 36).half_angle_rad / kDegToRad, 20.0, 1.0 + 1e-4);
}

TEST(DirectionCone, DirectionsAllAroundHaveNoAxis) {
  PointCloud cloud;
  for (const float s : {1.f, -1.f})
    for (const Eigen::Vector3f d : {Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitZ()})
      cloud.points.push_back(3.f * s * d);
  const DirectionCone cone = directionCone(cloud, 0.9, 1);
  EXPECT_EQ(cone.points, 6u);
  EXPECT_DOUBLE_EQ(cone.half_angle_rad, std::numbers::pi);
  EXPECT_EQ(directionCone(PointCloud{}, 0.9, 1).points, 0u);
}

}  // namespace
}  // namespace raves
