#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raves/core/camera.hpp"
#include "raves/core/transform.hpp"
#include "raves/features/line_directions.hpp"

namespace raves {
namespace {

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) / kDegToRad;
}

// Segments of 3D lines along three directions (in front of the camera), projected with half-pixel noise, plus
// short random clutter segments.
std::vector<LineSegment2D> projectedSegments(const CameraModel& camera, const std::vector<Eigen::Vector3d>& directions,
                                             std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<LineSegment2D> segments;
  for (std::size_t d = 0; d < directions.size(); ++d)
    for (int k = 0; k < 40; ++k) {
      const Eigen::Vector3d start(3 * u(rng), 2 * u(rng), 6 + 2 * u(rng));
      const auto a = camera.project(start);
      const auto b = camera.project(start + 0.6 * directions[d]);
      if (!a || !b || !camera.inImage(*a) || !camera.inImage(*b)) continue;
      LineSegment2D s;
      s.a = (*a + Eigen::Vector2d(noise(rng), noise(rng))).cast<float>();
      s.b = (*b + Eigen::Vector2d(noise(rng), noise(rng))).cast<float>();
      if (s.length() > 30) segments.push_back(s);
    }
  for (int k = 0; k < 60; ++k) {
    LineSegment2D s;
    s.a = Eigen::Vector2f(640 + 600 * u(rng), 360 + 340 * u(rng));
    s.b = s.a + Eigen::Vector2f(25 * u(rng), 25 * u(rng));
    segments.push_back(s);
  }
  return segments;
}

TEST(LineDirections, VanishingDirectionsOfProjectedLinesAreTheirThreeDirections) {
  const PinholeCamera camera(1280, 720, 800, 800, 640, 360);
  std::mt19937 rng(5);
  const std::vector<Eigen::Vector3d> truth{Eigen::Vector3d(0.1, 1, 0.05).normalized(),
                                           Eigen::Vector3d(1, -0.1, 0.4).normalized(),
                                           Eigen::Vector3d(-0.4, 0.0, 1).normalized()};
  const auto found = vanishingDirections(projectedSegments(camera, truth, rng), camera, 3);
  ASSERT_EQ(found.size(), 3u);
  for (const auto& t : truth) {
    double best = 90;
    for (const auto& f : found) best = std::min(best, angleDeg(f.direction, t));
    EXPECT_LT(best, 0.5) << t.transpose();
  }
}

TEST(LineDirections, EdgeDirectionsFindTheDominantOnesAmongScatteredEdges) {
  std::mt19937 rng(9);
  std::normal_distribution<float> n(0.f, 1.f);
  const Eigen::Vector3f up(0, 0, 1), along(0.8f, 0.6f, 0);
  std::vector<Eigen::Vector3f> directions;
  for (int k = 0; k < 300; ++k) directions.push_back((up + 0.02f * Eigen::Vector3f(n(rng), n(rng), n(rng))).normalized());
  for (int k = 0; k < 200; ++k) directions.push_back((-along + 0.02f * Eigen::Vector3f(n(rng), n(rng), n(rng))).normalized());
  for (int k = 0; k < 200; ++k) directions.push_back(Eigen::Vector3f(n(rng), n(rng), n(rng)).normalized());
  directions.push_back(Eigen::Vector3f::Zero());  // an edge with no direction is skipped
  const auto found = edgeDirections(directions, 2);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_LT(angleDeg(found[0].direction, up.cast<double>()), 0.5);
  EXPECT_LT(angleDeg(found[1].direction, along.cast<double>()), 0.5);
  EXPECT_GT(found[0].support, found[1].support);
}

}  // namespace
}  // namespace raves
