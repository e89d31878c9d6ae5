#pragma once
// Helpers for the io tests: writing literal files and a small cloud with every channel.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "raves/core/error.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves::test {

inline std::filesystem::path writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// n points with intensity, ring and time, values chosen to exercise float precision.
inline PointCloud sampleCloud(std::size_t n) {
  PointCloud c;
  c.resize(n, {true, true, true});
  for (std::size_t i = 0; i < n; ++i) {
    c.points[i] = Eigen::Vector3f(0.1f * float(i) - 3.3f, 1.0f / float(i + 1), -2.5f + 1e-3f * float(i * i));
    c.intensity[i] = float(i % 256) / 3.0f;
    c.ring[i] = std::uint16_t(i % 64);
    c.time[i] = 1e-5 * double(i) + 1.0 / 3.0;
  }
  return c;
}

inline void expectSameCloud(const PointCloud& a, const PointCloud& b, bool ring_and_time = true) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.hasIntensity(), b.hasIntensity());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.points[i], b.points[i]) << i;
    if (a.hasIntensity()) {
      ASSERT_EQ(a.intensity[i], b.intensity[i]) << i;
    }
  }
  if (!ring_and_time) return;
  EXPECT_EQ(a.ring, b.ring);
  EXPECT_EQ(a.time, b.time);
}

/// Asserts that `f` throws InputError whose message contains `fragment`.
template <typename F>
void expectInputError(F&& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no InputError (expected one mentioning '" << fragment << "')";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace raves::test
