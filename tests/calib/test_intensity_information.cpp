// The mutual information of intensity and grey: highest at the true pose, blind to the intensity's scale, and
// near zero, not inflated, where intensity and grey are unrelated.
#include <gtest/gtest.h>

#include <random>

#include "raves/calib/intensity_information.hpp"
#include "raves/core/transform.hpp"
#include "simulated_scenes.hpp"

namespace raves {
namespace {

TEST(IntensityInformation, HighestAtTheTruePose) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  const IntensityInformation information(c.clouds.front(), c.image, *c.camera);
  ASSERT_TRUE(information.usable());
  const double at_truth = *information.bits(c.T_camera_lidar);
  std::printf("at the truth: %.3f bits\n", at_truth);
  EXPECT_GT(at_truth, 0.2);
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (const auto& [deg, m] : {std::pair{2.0, 0.0}, std::pair{0.0, 0.2}, std::pair{5.0, 0.3}})
    for (int k = 0; k < 4; ++k) {
      Vector6d step;
      step << Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized() * deg * kDegToRad,
          Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized() * m;
      const auto off = information.bits(perturbLeft(c.T_camera_lidar, step));
      ASSERT_TRUE(off);
      EXPECT_LT(*off, at_truth) << deg << " deg, " << m << " m away";
    }
}

TEST(IntensityInformation, TheIntensityScaleDoesNotMatter) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  PointCloud unit = c.clouds.front();
  for (float& i : unit.intensity) i = i / 255.0f;
  const double as_recorded = *IntensityInformation(c.clouds.front(), c.image, *c.camera).bits(c.T_camera_lidar);
  EXPECT_DOUBLE_EQ(*IntensityInformation(unit, c.image, *c.camera).bits(c.T_camera_lidar), as_recorded);
}

TEST(IntensityInformation, UnrelatedIntensityScoresNearZero) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  PointCloud shuffled = c.clouds.front();
  std::mt19937 rng(9);
  std::shuffle(shuffled.intensity.begin(), shuffled.intensity.end(), rng);
  // A few thousand points in view: the plain estimate's bias, about (32 - 1)^2 / (2 n ln 2) bits (0.23 at n = 3000),
  // is taken off.
  const IntensityInformation information(shuffled, c.image, *c.camera, 6000);
  const auto bits = information.bits(c.T_camera_lidar);
  ASSERT_TRUE(bits);
  std::printf("shuffled intensity: %.3f bits\n", *bits);
  EXPECT_LT(std::abs(*bits), 0.03);
}

TEST(IntensityInformation, NoScoreWithoutIntensityOrPointsInView) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  PointCloud bare = c.clouds.front();
  bare.intensity.clear();
  EXPECT_FALSE(IntensityInformation(bare, c.image, *c.camera).bits(c.T_camera_lidar));
  PointCloud constant = c.clouds.front();
  std::fill(constant.intensity.begin(), constant.intensity.end(), 7.0f);
  EXPECT_FALSE(IntensityInformation(constant, c.image, *c.camera).usable());
  // Turned to look away from the scene.
  const Eigen::Isometry3d away = perturbLeft(c.T_camera_lidar, (Vector6d() << 0, M_PI, 0, 0, 0, 0).finished());
  const IntensityInformation information(c.clouds.front(), c.image, *c.camera);
  const auto bits = information.bits(away);
  if (bits) std::printf("looking away: %.3f bits\n", *bits);
  EXPECT_FALSE(bits.has_value());
}

}  // namespace
}  // namespace raves
