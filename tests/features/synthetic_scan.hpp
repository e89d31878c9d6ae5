#pragma once
// A tiny ray-cast scene for the feature tests and benchmarks: a floor, a wall behind, and a box on the floor,
// scanned densely (Livox-like random rays in a forward field of view) or as a spinning sweep with rings.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "raves/core/point_cloud.hpp"

namespace raves::test {

struct Segment3 {
  Eigen::Vector3f a, b;
  Eigen::Vector3f dir() const { return (b - a).normalized(); }
  float length() const { return (b - a).norm(); }
  float distance(const Eigen::Vector3f& p) const {
    const Eigen::Vector3f d = b - a;
    const float t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0f, 1.0f);
    return (p - (a + t * d)).norm();
  }
};

struct BoxScene {
  Eigen::Vector3f sensor{0.0f, 0.0f, 1.2f};
  float wall_x = 6.0f, wall_half_width = 5.0f, wall_height = 3.0f;  // wall plane x = wall_x
  Eigen::Vector3f box_min{3.0f, 0.3f, 0.0f}, box_max{3.8f, 1.3f, 0.8f};

  /// Distance along the unit ray from the sensor to the first surface, if any within max_range.
  std::optional<float> cast(const Eigen::Vector3f& dir, float max_range = 100.0f) const {
    float best = max_range;
    bool hit = false;
    const Eigen::Vector3f& o = sensor;
    if (dir.z() < -1e-6f) {  // floor z = 0
      const float t = -o.z() / dir.z();
      if (t > 0 && t < best) best = t, hit = true;
    }
    if (dir.x() > 1e-6f) {  // wall
      const float t = (wall_x - o.x()) / dir.x();
      const Eigen::Vector3f p = o + t * dir;
      if (t > 0 && t < best && std::abs(p.y()) <= wall_half_width && p.z() >= 0 && p.z() <= wall_height)
        best = t, hit = true;
    }
    float t0 = 0.0f, t1 = std::numeric_limits<float>::max();  // box slabs
    bool inBox = true;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(dir[k]) < 1e-9f) {
        if (o[k] < box_min[k] || o[k] > box_max[k]) inBox = false;
        continue;
      }
      float a = (box_min[k] - o[k]) / dir[k], b = (box_max[k] - o[k]) / dir[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (inBox && t0 <= t1 && t0 > 0 && t0 < best) best = t0, hit = true;
    if (!hit) return std::nullopt;
    return best;
  }

  /// Box edges (12) and the wall-floor line: every true 3D edge of the scene, in the sensor frame.
  std::vector<Segment3> trueEdges() const {
    std::vector<Segment3> s;
    const Eigen::Vector3f& a = box_min;
    const Eigen::Vector3f& b = box_max;
    auto c = [&](int i) { return Eigen::Vector3f(i & 1 ? b.x() : a.x(), i & 2 ? b.y() : a.y(), i & 4 ? b.z() : a.z()); };
    for (int i = 0; i < 8; ++i)
      for (int k = 0; k < 3; ++k)
        if (!(i & (1 << k))) s.push_back({c(i) - sensor, c(i | (1 << k)) - sensor});
    s.push_back({Eigen::Vector3f(wall_x, -wall_half_width, 0) - sensor, Eigen::Vector3f(wall_x, wall_half_width, 0) - sensor});
    for (float y : {-wall_half_width, wall_half_width})  // the wall's vertical ends and top
      s.push_back({Eigen::Vector3f(wall_x, y, 0) - sensor, Eigen::Vector3f(wall_x, y, wall_height) - sensor});
    s.push_back({Eigen::Vector3f(wall_x, -wall_half_width, wall_height) - sensor,
                 Eigen::Vector3f(wall_x, wall_half_width, wall_height) - sensor});
    return s;
  }
  /// One box edge between corners (bit 0: x max, bit 1: y max, bit 2: z max), in the sensor frame.
  Segment3 boxEdge(int from, int to) const {
    auto c = [&](int i) {
      return Eigen::Vector3f(i & 1 ? box_max.x() : box_min.x(), i & 2 ? box_max.y() : box_min.y(),
                             i & 4 ? box_max.z() : box_min.z());
    };
    return {c(from) - sensor, c(to) - sensor};
  }
};

/// Livox-like: n random rays, uniform in azimuth within +-half_h_deg and elevation within +-half_v_deg.
/// Points are in the sensor frame (origin at the sensor).
inline PointCloud denseScan(const BoxScene& scene, std::size_t n, float noise_sigma = 0.005f, std::uint32_t seed = 1,
                            float half_h_deg = 35.0f, float half_v_deg = 30.0f) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<float> az(-half_h_deg, half_h_deg), el(-half_v_deg, half_v_deg);
  std::normal_distribution<float> noise(0.0f, noise_sigma);
  PointCloud cloud;
  cloud.points.reserve(n);
  constexpr float kDeg = 3.14159265f / 180.0f;
  while (cloud.points.size() < n) {
    const float a = az(gen) * kDeg, e = el(gen) * kDeg;
    const Eigen::Vector3f d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    const auto r = scene.cast(d);
    if (!r) continue;
    cloud.points.push_back((*r + noise(gen)) * d);
  }
  return cloud;
}

/// Spinning sweep: one ring per elevation (degrees), azimuth step in degrees over 360, with ring indices.
/// Points are in the sensor frame, in scan order (ring by ring, azimuth increasing).
inline PointCloud spinningScan(const BoxScene& scene, const std::vector<float>& elevations_deg, float azimuth_step_deg,
                               float noise_sigma = 0.01f, std::uint32_t seed = 2, bool with_ring = true,
                               float azimuth_offset_deg = 0.0f) {
  std::mt19937 gen(seed);
  std::normal_distribution<float> noise(0.0f, noise_sigma);
  PointCloud cloud;
  constexpr float kDeg = 3.14159265f / 180.0f;
  const int steps = int(std::lround(360.0f / azimuth_step_deg));
  for (std::size_t r = 0; r < elevations_deg.size(); ++r) {
    const float e = elevations_deg[r] * kDeg;
    for (int s = 0; s < steps; ++s) {
      const float a = (-180.0f + azimuth_offset_deg + s * azimuth_step_deg) * kDeg;
      const Eigen::Vector3f d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
      const auto range = scene.cast(d, 80.0f);
      if (!range) continue;
      cloud.points.push_back((*range + noise(gen)) * d);
      if (with_ring) cloud.ring.push_back(std::uint16_t(r));
    }
  }
  return cloud;
}

inline std::vector<float> vlp16Elevations() {
  std::vector<float> e;
  for (int i = 0; i < 16; ++i) e.push_back(-15.0f + 2.0f * i);
  return e;
}
/// HDL-64-like: 64 beams from +2 to -24.8 degrees.
inline std::vector<float> hdl64Elevations() {
  std::vector<float> e;
  for (int i = 0; i < 64; ++i) e.push_back(2.0f - 26.8f * i / 63.0f);
  return e;
}

/// A VLP-16 scene: the box taller and closer so that ~10 rings cross it, sensor 1 m up.
inline BoxScene sparseBoxScene() {
  BoxScene s;
  s.sensor = {0.0f, 0.0f, 1.0f};
  s.wall_x = 8.0f;
  s.wall_half_width = 6.0f;
  s.wall_height = 4.0f;
  s.box_min = {3.0f, 0.4f, 0.0f};
  s.box_max = {4.0f, 1.6f, 1.2f};
  return s;
}

}  // namespace raves::test
