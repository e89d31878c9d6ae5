// Scan patterns: the beam tables of the spinning models and the rosette's growing coverage.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "raves/core/transform.hpp"
#include "raves/sim/lidar_models.hpp"

namespace raves::sim {
namespace {

std::vector<double> measuredElevations(const LidarModel& m) {
  // One column of firings, converted back to angles.
  const auto shots = emissions(m, 0.0, 0.5 / (m.columns_per_revolution * m.rotation_hz));
  std::vector<double> e(m.beams);
  for (const Emission& s : shots) e[s.ring] = std::asin(s.direction.z()) * kRadToDeg;
  return e;
}

TEST(ScanPatterns, Vlp16HasSixteenBeamsTwoDegreesApart) {
  const LidarModel m = lidarModel(LidarKind::Vlp16);
  const auto e = measuredElevations(m);
  ASSERT_EQ(e.size(), 16u);
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(e[i], -15.0 + 2.0 * i, 1e-4);
  EXPECT_NEAR(m.points_per_second, 288000, 1);
}

TEST(ScanPatterns, Hdl64IsNonUniformFromMinus24p8ToPlus2) {
  const auto e = measuredElevations(lidarModel(LidarKind::Hdl64));
  ASSERT_EQ(e.size(), 64u);
  EXPECT_NEAR(e.front(), -24.8, 1e-3);
  EXPECT_NEAR(e.back(), 2.0, 1e-3);
  // The upper block is denser (1/3 deg) than the lower one (~1/2 deg).
  EXPECT_NEAR(e[63] - e[62], 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(e[1] - e[0], 0.515, 0.01);
}

TEST(ScanPatterns, Os1HasOneHundredTwentyEightUniformBeamsOverFortyFiveDegrees) {
  const auto e = measuredElevations(lidarModel(LidarKind::Os1_128));
  ASSERT_EQ(e.size(), 128u);
  EXPECT_NEAR(e.back() - e.front(), 45.0, 1e-3);
  for (int i = 1; i < 128; ++i) EXPECT_NEAR(e[i] - e[i - 1], 45.0 / 127, 1e-3);
}

TEST(ScanPatterns, SpinningSweepCoversTheFullCircleAtTheAzimuthResolution) {
  const LidarModel m = lidarModel(LidarKind::Vlp16);
  const auto shots = emissions(m, 0.0, m.sweepSeconds());
  EXPECT_EQ(shots.size(), std::size_t(16 * 1800));
  std::set<long> azimuths;
  for (const Emission& s : shots) azimuths.insert(std::lround(std::atan2(s.direction.y(), s.direction.x()) * kRadToDeg * 5));
  EXPECT_GE(azimuths.size(), 1800u);  // 0.2 degree steps all round
  // The sweep starts facing backwards and rotates clockwise.
  EXPECT_LT(shots.front().direction.x(), -0.9);
}

TEST(ScanPatterns, AzimuthWindowKeepsTheFiringsInsideIt) {
  LidarModel m = lidarModel(LidarKind::Os1_128);
  m.azimuth_window_deg = std::array{150.0, -150.0};  // 60 degrees across the back
  const auto shots = emissions(m, 0.0, m.sweepSeconds());
  EXPECT_NEAR(double(shots.size()), 128 * 1024 / 6.0, 128 * 2);
  for (const Emission& s : shots) {
    const double azimuth = std::atan2(s.direction.y(), s.direction.x()) * kRadToDeg;
    ASSERT_TRUE(azimuth >= 150.0 - 1e-3 || azimuth <= -150.0 + 1e-3) << azimuth;
  }
  EXPECT_TRUE(inFieldOfView(m, Eigen::Vector3d(-1, 0, 0)));
  EXPECT_FALSE(inFieldOfView(m, Eigen::Vector3d(1, 0, 0)));
}

double rosetteCoverage(double seconds) {
  const LidarModel m = lidarModel(LidarKind::LivoxAvia);
  const auto shots = emissions(m, 0.0, seconds);
  // Cells of 0.25 x 0.25 degrees (about the beam footprint) inside the elliptic field of view.
  std::set<std::pair<int, int>> hit;
  for (const Emission& s : shots)
    hit.insert({int(std::floor(std::atan2(s.direction.y(), s.direction.x()) * kRadToDeg * 4)),
                int(std::floor(std::asin(s.direction.z()) * kRadToDeg * 4))});
  int inside = 0;
  for (int a = -141; a < 141; ++a)
    for (int b = -155; b < 155; ++b) {
      const double u = (a + 0.5) / 140.8, v = (b + 0.5) / 154.4;
      inside += u * u + v * v <= 1.0;
    }
  return double(hit.size()) / inside;
}

TEST(ScanPatterns, RosetteCoverageGrowsWithIntegrationTime) {
  const double c01 = rosetteCoverage(0.1), c05 = rosetteCoverage(0.5), c2 = rosetteCoverage(2.0);
  EXPECT_LT(c01, c05);
  EXPECT_LT(c05, c2);
  std::printf("rosette coverage: %.3f after 0.1 s, %.3f after 0.5 s, %.3f after 2 s\n", c01, c05, c2);
  EXPECT_LT(c01, 0.5);
  EXPECT_GT(c2, 0.85);
}

TEST(ScanPatterns, RosetteStaysInsideItsFieldOfView) {
  const LidarModel m = lidarModel(LidarKind::LivoxAvia);
  for (const Emission& s : emissions(m, 0.0, 0.05)) EXPECT_TRUE(inFieldOfView(m, s.direction.cast<double>() * 0.999));
  EXPECT_NEAR(m.points_per_second, 240000, 1);
}

}  // namespace
}  // namespace raves::sim
