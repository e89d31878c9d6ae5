// Depth-continuous edges from voxel plane intersections, on synthetic dense (Livox-like) and sparse (VLP-16,
// HDL-64-like) scans of a box on a floor in front of a wall.
#include <gtest/gtest.h>

#include <cmath>

#include "raves/features/depth_edges.hpp"
#include "synthetic_scan.hpp"

namespace raves {
namespace {

using test::BoxScene;
using test::Segment3;

const float kCos5 = std::cos(5.0f * 3.14159265f / 180.0f);

struct Quality {
  std::size_t total = 0, onTrueEdge = 0, rightDirection = 0, farFromAnyEdge = 0;
};

Quality assess(const std::vector<EdgePoint3D>& edges, const std::vector<Segment3>& truth, float tol) {
  Quality q;
  q.total = edges.size();
  for (const auto& e : edges) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < truth.size(); ++i)
      if (truth[i].distance(e.point) < truth[best].distance(e.point)) best = i;
    const float d = truth[best].distance(e.point);
    if (d < tol) {
      ++q.onTrueEdge;
      if (e.hasDirection() && std::abs(e.direction.dot(truth[best].dir())) > kCos5) ++q.rightDirection;
    }
    if (d > 0.1f) ++q.farFromAnyEdge;
  }
  return q;
}

// Fraction of the segment (ends trimmed) with an edge point within tol and a direction within 5 degrees.
double coverage(const std::vector<EdgePoint3D>& edges, const Segment3& s, float tol, float trim = 0.05f) {
  int n = 0, hit = 0;
  for (float t = trim; t <= s.length() - trim; t += 0.02f) {
    const Eigen::Vector3f p = s.a + t * s.dir();
    ++n;
    for (const auto& e : edges)
      if ((e.point - p).norm() < tol && std::abs(e.direction.dot(s.dir())) > kCos5) {
        ++hit;
        break;
      }
  }
  return n ? double(hit) / n : 0.0;
}

TEST(DepthEdges, DenseCloudFindsTheBoxEdgesAndFewFalseOnes) {
  const BoxScene scene;
  const PointCloud cloud = test::denseScan(scene, 200000);
  DepthEdgeStats stats;
  const auto edges = extractDepthEdges(cloud, {}, &stats);
  ASSERT_FALSE(edges.empty());
  const auto q = assess(edges, scene.trueEdges(), 0.03f);
  EXPECT_GT(q.onTrueEdge, 0.95 * q.total) << q.onTrueEdge << " of " << q.total;
  EXPECT_GT(q.rightDirection, 0.95 * q.onTrueEdge);
  EXPECT_LT(q.farFromAnyEdge, 0.02 * q.total + 5);
  // Corner bits: 1 = x max, 2 = y max, 4 = z max. Front-top (x min, z max) along y; the visible vertical
  // edge (x min, y min); the side-top edge (y min, z max) along x; front-bottom on the floor.
  EXPECT_GT(coverage(edges, scene.boxEdge(4, 6), 0.03f), 0.7) << "front-top";
  EXPECT_GT(coverage(edges, scene.boxEdge(0, 4), 0.03f), 0.7) << "vertical";
  EXPECT_GT(coverage(edges, scene.boxEdge(4, 5), 0.03f), 0.7) << "side-top";
  EXPECT_GT(coverage(edges, scene.boxEdge(0, 2), 0.03f), 0.6) << "front-bottom";
  // The unoccluded part of the wall-floor line.
  const Segment3 wallFloor{Eigen::Vector3f(scene.wall_x, -3.0f, 0) - scene.sensor, Eigen::Vector3f(scene.wall_x, 0.0f, 0) - scene.sensor};
  EXPECT_GT(coverage(edges, wallFloor, 0.04f), 0.6) << "wall-floor";
  // Every sample has a unit direction and a line id.
  for (const auto& e : edges) {
    EXPECT_NEAR(e.direction.norm(), 1.0f, 1e-4f);
    EXPECT_GE(e.line_id, 0);
    EXPECT_EQ(e.kind, EdgeKind::PlaneIntersection);
  }
  ASSERT_EQ(stats.scales.size(), 3u);
  std::size_t sum = 0;
  for (const auto& s : stats.scales) sum += s.points;
  EXPECT_EQ(sum, edges.size());
}

TEST(DepthEdges, IsDeterministic) {
  const BoxScene scene;
  const PointCloud cloud = test::denseScan(scene, 60000);
  const auto a = extractDepthEdges(cloud), b = extractDepthEdges(cloud);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].point, b[i].point);
    EXPECT_EQ(a[i].line_id, b[i].line_id);
  }
}

TEST(DepthEdges, FlatFloorAloneGivesNoEdges) {
  PointCloud cloud;
  std::mt19937 gen(4);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  for (int i = 0; i < 80000; ++i) cloud.points.emplace_back(u(gen), u(gen), -1.5f + noise(gen));
  EXPECT_EQ(extractDepthEdges(cloud).size(), 0u);
  EXPECT_TRUE(extractDepthEdges(PointCloud{}).empty());
  DepthEdgeOptions bad;
  bad.voxel_sizes = {0.0f};
  EXPECT_THROW(extractDepthEdges(cloud, bad), std::invalid_argument);
}

TEST(DepthEdges, SparseVlp16SweepFindsTheVerticalBoxEdge) {
  const BoxScene scene = test::sparseBoxScene();
  const PointCloud cloud = test::spinningScan(scene, test::vlp16Elevations(), 0.2f);
  const auto edges = extractDepthEdges(cloud);
  ASSERT_FALSE(edges.empty());
  const auto q = assess(edges, scene.trueEdges(), 0.05f);
  EXPECT_GT(q.onTrueEdge, 0.85 * q.total) << q.onTrueEdge << " of " << q.total;
  EXPECT_GT(q.rightDirection, 0.9 * q.onTrueEdge);
  // The front face meets the visible side face (x min, y min) along the vertical.
  EXPECT_GT(coverage(edges, scene.boxEdge(0, 4), 0.05f), 0.5);
}

TEST(DepthEdges, SparseHdl64SweepFindsBoxEdges) {
  BoxScene scene;  // the small box, 3 m away; the sensor 1.2 m up sees its top
  const PointCloud cloud = test::spinningScan(scene, test::hdl64Elevations(), 0.17f, 0.01f);
  const auto edges = extractDepthEdges(cloud);
  const auto q = assess(edges, scene.trueEdges(), 0.05f);
  EXPECT_GT(q.onTrueEdge, 0.85 * q.total) << q.onTrueEdge << " of " << q.total;
  EXPECT_GT(coverage(edges, scene.boxEdge(0, 4), 0.05f), 0.5) << "vertical";
  EXPECT_GT(coverage(edges, scene.boxEdge(4, 6), 0.05f), 0.5) << "front-top";
}

}  // namespace
}  // namespace raves
