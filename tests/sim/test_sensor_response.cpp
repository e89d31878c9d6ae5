// The camera's response: the gamma table encodes as the power law does, and the cheap per-pixel noise has the
// mean and spread of a standard normal.
#include <gtest/gtest.h>

#include <cmath>

#include "raves/sim/random.hpp"
#include "raves/sim/sensor_response.hpp"

namespace raves::sim {
namespace {

TEST(SensorResponse, GammaTableEncodesAsThePowerLaw) {
  const GammaEncoder encode;
  int differing = 0;
  for (int i = 0; i <= 200000; ++i) {
    const float v = float(i) / 200000.0f * (float(i) / 200000.0f);  // dense in the dark end, where steps are short
    differing += encode(v) != std::lround(255.0f * std::pow(v, 1.0f / 2.2f));
  }
  EXPECT_LE(differing, 20);  // only values within float rounding of a step boundary
  EXPECT_EQ(encode(0.0f), 0);
  EXPECT_EQ(encode(1.0f), 255);
}

TEST(SensorResponse, NearGaussianNoiseHasUnitSpread) {
  double sum = 0, squares = 0, fourth = 0;
  constexpr int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double g = toNearGaussian(hash64(5, std::uint64_t(i)));
    sum += g, squares += g * g, fourth += g * g * g * g;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(squares / n, 1.0, 0.01);
  EXPECT_NEAR(fourth / n, 2.8, 0.1);  // Irwin-Hall of four: 2.8 (a normal has 3), so tails are only a little light
}

}  // namespace
}  // namespace raves::sim
