// Intensity edges lifted to 3D lie on the photo's edges under the ground truth, and run along them.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "raves/core/transform.hpp"
#include "raves/features/image_edges.hpp"
#include "raves/features/intensity_edges.hpp"
#include "raves/sim/simulation.hpp"

namespace raves {
namespace {

struct Agreement {
  double near_edge = 0.0;  ///< fraction of projected edge points within 1 px of an image edge
  std::size_t tested = 0;
};

Agreement agreementWithImage(const std::vector<EdgePoint3D>& edges, const sim::SimulatedCase& c,
                             const Eigen::Isometry3d& T) {
  const EdgeDistanceMap dt = edgeDistanceTransform(detectImageEdges(c.image));
  Agreement a;
  std::size_t near = 0;
  for (const auto& e : edges) {
    const auto px = c.camera->project(T * e.point.cast<double>());
    if (!px || !c.camera->inImage(*px, 1)) continue;
    ++a.tested;
    near += dt.distance.at(int(std::lround(px->x())), int(std::lround(px->y()))) <= 1.0f;
  }
  a.near_edge = a.tested ? double(near) / double(a.tested) : 0.0;
  return a;
}

sim::SimulatedCase denseIndoorCase() {
  sim::SimulationOptions o;
  o.seed = 21;
  o.scene = sim::SceneKind::Indoor;
  o.integration_s = 1.0;
  o.image_width = 640;
  return sim::simulate(o);
}

TEST(IntensityEdges, LieOnImageEdgesUnderTheGroundTruthAndNotOneDegreeAway) {
  const sim::SimulatedCase c = denseIndoorCase();
  const auto edges = extractIntensityEdges(c.clouds.front());
  ASSERT_GT(edges.size(), 500u);
  for (const auto& e : edges) {
    EXPECT_EQ(e.kind, EdgeKind::IntensityChange);
    EXPECT_NEAR(e.direction.norm(), 1.0f, 1e-4f);
  }
  const Agreement truth = agreementWithImage(edges, c, c.T_camera_lidar);
  Eigen::Isometry3d off = c.T_camera_lidar;
  off.linear() = expSO3(Eigen::Vector3d(0.3, 1, 0).normalized() * 1.0 * kDegToRad) * off.rotation();
  const Agreement rotated = agreementWithImage(edges, c, off);
  ASSERT_GT(truth.tested, 300u);
  std::printf("within 1 px of an image edge: %.3f under the ground truth, %.3f rotated by 1 degree\n",
              truth.near_edge, rotated.near_edge);
  EXPECT_GT(truth.near_edge, 0.5);
  EXPECT_GT(truth.near_edge - rotated.near_edge, 0.1);
}

// A local map's points scatter about their surfaces by the registration error (2-3 cm RMS on simulated maps) and
// by range noise: with a map's settings a surface is still continuous, and its reflectivity edges still count,
// where bounding the depth spread drops many.
TEST(IntensityEdges, SurviveCentimetresOfRangeScatterWithAMapsSettings) {
  const sim::SimulatedCase c = denseIndoorCase();
  PointCloud scattered = c.clouds.front();
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  for (auto& p : scattered.points) p += p.normalized() * noise(rng);
  const IntensityEdgeOptions map = IntensityEdgeOptions::spinningMap();
  const auto clean = extractIntensityEdges(c.clouds.front(), map);
  const auto edges = extractIntensityEdges(scattered, map);
  IntensityEdgeOptions spread_bounded = map;
  spread_bounded.max_depth_spread = IntensityEdgeOptions{}.max_depth_spread;
  const auto bounded = extractIntensityEdges(scattered, spread_bounded);
  const Agreement truth = agreementWithImage(edges, c, c.T_camera_lidar);
  std::printf("%zu intensity edge points without scatter, %zu with 5 cm (%zu with the spread bounded); within 1 px "
              "of an image edge: %.3f\n",
              clean.size(), edges.size(), bounded.size(), truth.near_edge);
  EXPECT_GT(double(edges.size()), 0.9 * double(clean.size()));
  EXPECT_LT(double(bounded.size()), 0.7 * double(edges.size()));
  EXPECT_GT(truth.near_edge, 0.5);
}

// A bright board 3 m away in front of a wall 6 m away whose paint changes at y = 1 m: the paint's edge is an
// intensity edge, the board's outline is an occlusion (the depth edges' business, with an ambiguous depth here).
// Both settings tell them apart: a static rig's (by the depth's spread) and a map's (by its jumps).
TEST(IntensityEdges, KeepPaintEdgesAndDropOcclusionOutlines) {
  PointCloud cloud;
  std::mt19937 rng(9);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  for (double az = -20; az <= 20; az += 0.1)
    for (double el = -12; el <= 12; el += 0.1) {
      const Eigen::Vector3d ray(1.0, std::tan(az * kDegToRad), std::tan(el * kDegToRad));
      const double board_y = 3.0 * ray.y(), board_z = 3.0 * ray.z();  // where the ray meets the board's plane
      const bool on_board = board_y > -0.5 && board_y < -0.1 && std::abs(board_z) < 0.4;
      const double range = on_board ? 3.0 : 6.0;
      const Eigen::Vector3d p = ray * range;
      cloud.points.push_back((p + p.normalized() * noise(rng)).cast<float>());
      cloud.intensity.push_back(on_board ? 220.0f : p.y() > 1.0 ? 150.0f : 40.0f);
    }
  for (const IntensityEdgeOptions& options : {IntensityEdgeOptions{}, IntensityEdgeOptions::spinningMap()}) {
    const auto edges = extractIntensityEdges(cloud, options);
    ASSERT_GT(edges.size(), 50u);
    std::size_t on_paint = 0;
    for (const auto& e : edges) on_paint += e.point.x() > 5.5f && std::abs(e.point.y() - 1.0f) < 0.05f;
    std::printf("%zu intensity edge points, %zu on the paint edge\n", edges.size(), on_paint);
    EXPECT_GT(double(on_paint), 0.95 * double(edges.size()));
  }
}

TEST(IntensityEdges, NoneWithoutIntensity) {
  sim::SimulatedCase c = denseIndoorCase();
  c.clouds.front().intensity.clear();
  EXPECT_TRUE(extractIntensityEdges(c.clouds.front()).empty());
}

}  // namespace
}  // namespace raves
