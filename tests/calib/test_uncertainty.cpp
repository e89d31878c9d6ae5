// The covariance widened to what the evidence can tell apart, and the warnings for weakly observed directions.
#include <gtest/gtest.h>

#include <cmath>

#include "raves/calib/uncertainty.hpp"

namespace raves {
namespace {

TEST(Uncertainty, DeviationsAreWidenedToTheSpreadAndTheSlides) {
  Matrix6d covariance = Matrix6d::Zero();
  covariance.diagonal() << 1e-6, 4e-6, 1e-6, 1e-4, 1e-4, 4e-4;  // deviations 1e-3, 2e-3, 1e-3 rad; 1, 1, 2 cm
  covariance(3, 5) = covariance(5, 3) = 1e-4;                      // correlation 0.5 between x and z
  const Vector6d spread = (Vector6d() << 4e-3, 1e-3, 0.0, 0.0, 0.03, 0.0).finished();
  const Eigen::Vector3d slides(0.05, 0.0, 0.01);
  const Matrix6d widened = widenedCovariance(covariance, spread, slides);
  const Vector6d sd = widened.diagonal().cwiseSqrt();
  EXPECT_NEAR(sd[0], 4e-3, 1e-12);  // the spread exceeds the deviation
  EXPECT_NEAR(sd[1], 2e-3, 1e-12);  // the deviation exceeds the spread: kept
  EXPECT_NEAR(sd[2], 1e-3, 1e-12);
  EXPECT_NEAR(sd[3], 0.05, 1e-12);  // the slide
  EXPECT_NEAR(sd[4], 0.03, 1e-12);  // the spread
  EXPECT_NEAR(sd[5], 0.02, 1e-12);  // neither exceeds it
  // Widening scales axes, so correlations are kept.
  EXPECT_NEAR(widened(3, 5) / (sd[3] * sd[5]), 0.5, 1e-12);
}

TEST(Uncertainty, OnlyDirectionsBeyondTheThresholdsAreWarnedOf) {
  Matrix6d covariance = Matrix6d::Zero();
  covariance.diagonal() << 1e-8, 1e-8, 1e-8, 1e-6, 1e-6, 0.01;  // translation along z: 10 cm
  const auto warnings = weakDirectionWarnings(covariance);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("translation is weakly observed along mostly camera z (forward)"), std::string::npos)
      << warnings[0];
  covariance(0, 0) = std::pow(0.5 * kDegToRad, 2);  // rotation about x: 0.5 deg
  EXPECT_EQ(weakDirectionWarnings(covariance).size(), 2u);
  covariance(5, 5) = 1e-6;
  covariance(0, 0) = 1e-8;
  EXPECT_TRUE(weakDirectionWarnings(covariance).empty());
}

}  // namespace
}  // namespace raves
