// The directions a solid-state LiDAR got no return along: free where scanned points bound them, unknown beyond
// the scanned region's hull and for a spinning LiDAR; and the information of a pose over an outdoor scan's sky.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raves/calib/free_space.hpp"
#include "raves/calib/intensity_information.hpp"
#include "raves/core/transform.hpp"
#include "raves/sim/simulation.hpp"

namespace raves {
namespace {

// The unit direction at azimuth `az` and elevation `el` (degrees) about +x, the LiDAR's boresight.
Eigen::Vector3d direction(double az_deg, double el_deg) {
  const double az = az_deg * kDegToRad, el = el_deg * kDegToRad;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

// Points 10 m away on a 0.1-degree lattice within 35 deg of +x, where `keep` says so.
template <typename Keep>
PointCloud coneCloud(const Keep& keep) {
  PointCloud cloud;
  for (double el = -35; el <= 35; el += 0.1)
    for (double az = -35; az <= 35; az += 0.1) {
      const Eigen::Vector3d d = direction(az, el);
      if (std::acos(d.x()) <= 35 * kDegToRad && keep(az, el)) cloud.points.push_back((10.0 * d).cast<float>());
    }
  return cloud;
}

double angleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDegToRad;
}

TEST(FreeSpace, AHoleInTheConeIsFreeAndBeyondItNothingIsKnown) {
  const Eigen::Vector3d hole = direction(15, 5);
  const FreeSpace free(coneCloud([&](double az, double el) { return angleBetweenDeg(direction(az, el), hole) > 5; }));
  ASSERT_TRUE(free.usable());
  EXPECT_NEAR(free.halfAngleDeg(), 35.0, 0.5);
  EXPECT_GE(free.cellDeg(), 0.2);
  EXPECT_LE(free.cellDeg(), 0.5);
  EXPECT_EQ(free.along(hole), FreeSpace::Ray::Free);
  EXPECT_EQ(free.along(7.0 * hole), FreeSpace::Ray::Free);  // any length
  EXPECT_EQ(free.along(direction(15, 12)), FreeSpace::Ray::Return);
  EXPECT_EQ(free.along(direction(0, 0)), FreeSpace::Ray::Return);
  EXPECT_EQ(free.along(direction(0, 45)), FreeSpace::Ray::Outside);
  EXPECT_EQ(free.along(direction(180, 0)), FreeSpace::Ray::Outside);
}

TEST(FreeSpace, SkyAtTheEdgeOfTheViewIsNotGuessedButSkyBetweenTreesIsFree) {
  // Ground and buildings up to 5 deg, the sky above, and two trunks 20 deg apart reaching 25 deg up.
  const FreeSpace free(
      coneCloud([](double az, double el) { return el <= 5 || (std::abs(std::abs(az) - 10) < 1 && el <= 25); }));
  ASSERT_TRUE(free.usable());
  EXPECT_EQ(free.along(direction(0, 15)), FreeSpace::Ray::Free);     // between the trunks
  EXPECT_EQ(free.along(direction(-10, 15)), FreeSpace::Ray::Return);  // a trunk
  EXPECT_EQ(free.along(direction(0, 30)), FreeSpace::Ray::Outside);   // above them: no point bounds it
  EXPECT_EQ(free.along(direction(30, 15)), FreeSpace::Ray::Outside);  // beside them
}

TEST(FreeSpace, ASpinningSweepHasNoCone) {
  PointCloud sweep;
  for (double el = -15; el <= 15; el += 2)
    for (double az = -180; az < 180; az += 0.2) sweep.points.push_back((10.0 * direction(az, el)).cast<float>());
  const FreeSpace free(sweep);
  EXPECT_FALSE(free.usable());
  EXPECT_EQ(free.along(direction(0, 0)), FreeSpace::Ray::Outside);
  EXPECT_FALSE(FreeSpace(PointCloud{}).usable());
}

TEST(FreeSpace, TheRingGapsOfACroppedSweepAreNotFree) {
  // Sixteen rings 2 deg apart, densely sampled, cropped to the 90 deg in front of a camera: a cone, but no sky.
  PointCloud cropped;
  for (double el = -15; el <= 15; el += 2)
    for (double az = -45; az <= 45; az += 0.02) cropped.points.push_back((10.0 * direction(az, el)).cast<float>());
  const FreeSpace free(cropped);
  int free_rays = 0, rays = 0;
  for (double el = -14; el <= 14; el += 0.25)
    for (double az = -40; az <= 40; az += 0.25, ++rays)
      free_rays += free.along(direction(az, el)) == FreeSpace::Ray::Free;
  EXPECT_EQ(free_rays, 0) << "of " << rays;
}

TEST(FreeSpace, TheSkyInformsAPoseWhereIntensityDoesNot) {
  // An outdoor scan, its intensities shuffled: only where the photo's sky lies against the LiDAR's tells poses apart.
  sim::SimulationOptions o;
  o.seed = 12;
  o.scene = sim::SceneKind::Outdoor;
  o.integration_s = 0.5;
  const sim::SimulatedCase c = sim::simulate(o);
  PointCloud shuffled = c.clouds.front();
  std::mt19937 rng(3);
  std::shuffle(shuffled.intensity.begin(), shuffled.intensity.end(), rng);
  const IntensityInformation information(shuffled, c.image, *c.camera);
  const auto at_truth = information.bits(c.T_camera_lidar);
  // Half a turn about the optical axis: the photo upside down over the same points.
  const Eigen::Isometry3d upside_down = perturbLeft(c.T_camera_lidar, (Vector6d() << 0, 0, M_PI, 0, 0, 0).finished());
  const auto turned = information.bits(upside_down);
  ASSERT_TRUE(at_truth && turned);
  std::printf("shuffled intensity: %.3f bits at the truth, %.3f upside down\n", *at_truth, *turned);
  EXPECT_GT(*at_truth, 0.1);
  EXPECT_LT(*turned, 0.5 * *at_truth);
}

}  // namespace
}  // namespace raves
