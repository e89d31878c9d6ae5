#include <gtest/gtest.h>

#include <random>

#include "raves/calib/first_estimate.hpp"
#include "raves/calib/rotation_search.hpp"
#include "raves/core/transform.hpp"

namespace raves {
namespace {

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

double nearestDeg(const std::vector<Eigen::Matrix3d>& rotations, const Eigen::Matrix3d& R) {
  double best = 180;
  for (const auto& Q : rotations) best = std::min(best, rotationAngleDeg(Q * R.transpose()));
  return best;
}

TEST(RotationSearch, UniformGridCoversEveryRotationWithinItsSpacing) {
  const auto grid = rotationGrid(6.0);
  std::mt19937 rng(3);
  double worst = 0;
  for (int k = 0; k < 60; ++k) worst = std::max(worst, nearestDeg(grid, randomRotation(rng)));
  EXPECT_LT(worst, 6.0);
}

TEST(RotationSearch, GridAroundARotationIsTheWholeGridWithinItsRadiusInOrder) {
  std::mt19937 rng(5);
  const Eigen::Matrix3d around = randomRotation(rng);
  const auto whole = rotationGrid(4.0);
  std::vector<Eigen::Matrix3d> expected;
  for (const auto& R : whole)
    if (rotationAngleDeg(R * around.transpose()) <= 25.0) expected.push_back(R);
  const auto ball = rotationGrid(4.0, around, 25.0);
  ASSERT_EQ(ball.size(), expected.size());
  EXPECT_GT(ball.size(), 100u);
  for (std::size_t i = 0; i < ball.size(); ++i) EXPECT_EQ(ball[i], expected[i]) << i;
}

TEST(RotationSearch, DirectionAlignedFamilyHoldsTheRotationThatMapsOneDirectionOntoTheOther) {
  std::mt19937 rng(11);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Vector3d lidar_dir = randomRotation(rng).col(0);
    // The image direction comes with an arbitrary sign; a decoy pair must not matter.
    const std::vector<LineDirection> lidar{{lidar_dir, 1.0}, {Eigen::Vector3d::UnitZ(), 1.0}};
    const std::vector<LineDirection> image{{-(R * lidar_dir), 1.0}};
    const auto family = directionAlignedRotations(lidar, image, 2.0);
    EXPECT_EQ(family.size(), 2u * 2u * 180u);
    EXPECT_LT(nearestDeg(family, R), 1.01);
  }
}

TEST(RotationSearch, CentreGridHoldsTheMiddleAndStaysInsideTheRadius) {
  const Eigen::Vector3d middle(0.3, -0.2, 1.0);
  const auto centres = centreGrid(middle, 0.5, 0.25);
  EXPECT_EQ(centres.size(), 33u);  // 1 + 6 + 12 + 8 + 6 grid points within 0.5 m
  for (const auto& c : centres) EXPECT_LE((c - middle).norm(), 0.5 + 1e-9);
  EXPECT_EQ(centreGrid(middle, 0.0, 0.25).size(), 1u);
}


TEST(FirstEstimate, AnUnverifiedCandidateMayLieBeyondTheGuessTrustOnlyWithinTheSlack) {
  FirstEstimateOptions options;
  EXPECT_TRUE(allowedByGuess(Eigen::Isometry3d::Identity(), options));  // no guess: everything
  options.initial = Eigen::Isometry3d::Identity();
  options.initial_radius_deg = 25.0;
  options.initial_trust_m = 1.0;
  auto turned = [](double deg) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(deg * kDegToRad, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    return T;
  };
  auto moved = [](double m) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(0, 0.6, 0.8) * m;  // the camera centre moves m the other way
    return T;
  };
  EXPECT_TRUE(allowedByGuess(turned(24.9), options));
  EXPECT_FALSE(allowedByGuess(turned(25.1), options));
  EXPECT_TRUE(allowedByGuess(turned(34.9), options, kUnverifiedGuessSlack));
  EXPECT_FALSE(allowedByGuess(turned(35.1), options, kUnverifiedGuessSlack));
  EXPECT_TRUE(allowedByGuess(moved(0.99), options));
  EXPECT_FALSE(allowedByGuess(moved(1.01), options));
  EXPECT_TRUE(allowedByGuess(moved(1.39), options, kUnverifiedGuessSlack));
  EXPECT_FALSE(allowedByGuess(moved(1.41), options, kUnverifiedGuessSlack));
}

}  // namespace
}  // namespace raves
