// Ring-wise depth discontinuities, creases and intensity steps, and ring estimation, on synthetic spinning sweeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "raves/features/ring_edges.hpp"
#include "raves/features/ring_estimation.hpp"
#include "synthetic_scan.hpp"

namespace raves {
namespace {

using test::Segment3;

const float kCos10 = std::cos(10.0f * 3.14159265f / 180.0f);

TEST(RingEdges, SilhouettesOfTheBoxInAVlp16Sweep) {
  const auto scene = test::sparseBoxScene();
  const PointCloud cloud = test::spinningScan(scene, test::vlp16Elevations(), 0.2f, 0.01f);
  RingEdgeOptions options;
  options.shadows = true;
  const RingEdges edges = extractRingEdges(cloud, options);
  EXPECT_EQ(edges.rings, 16);
  EXPECT_FALSE(edges.rings_estimated);
  // The box's right outline (x min, y max) against the wall, and the side face's back edge (x max, y min).
  const Segment3 right = scene.boxEdge(2, 6), back = scene.boxEdge(1, 5);
  int onRight = 0, onBack = 0, rightVertical = 0, far = 0;
  for (const auto& e : edges.edges) {
    if (e.kind != EdgeKind::DepthDiscontinuity) continue;
    ASSERT_GE(e.source_index, 0);
    EXPECT_EQ(e.point, cloud.points[std::size_t(e.source_index)]);
    const float dr = right.distance(e.point), db = back.distance(e.point);
    if (dr < 0.05f) {
      ++onRight;
      if (e.hasDirection() && std::abs(e.direction.dot(right.dir())) > kCos10) ++rightVertical;
    } else if (db < 0.1f) {  // the side face is seen at a grazing angle: its last return falls short
      ++onBack;
    } else {
      float d = 1e9f;
      for (const auto& s : scene.trueEdges()) d = std::min(d, s.distance(e.point));
      if (d > 0.1f) ++far;
    }
  }
  EXPECT_GE(onRight, 8);  // ~10 rings cross the box's 1.2 m
  EXPECT_GE(onBack, 6);
  EXPECT_GE(rightVertical, onRight - 2);
  EXPECT_LE(far, 4) << "discontinuities off the silhouettes";
  // The far sides lie on the wall, behind.
  ASSERT_FALSE(edges.shadows.empty());
  EXPECT_EQ(edges.shadows.size(), edges.discontinuities);
  for (const auto& s : edges.shadows) {
    EXPECT_EQ(s.kind, EdgeKind::Shadow);
    EXPECT_GT(s.point.norm(), 3.5f);  // behind the box front (about 3-3.4 m away)
  }
  // The front face bends into the visible side face along (x min, y min): creases there, few elsewhere.
  const Segment3 crease = scene.boxEdge(0, 4);
  int onCrease = 0, offCrease = 0;
  for (const auto& e : edges.edges) {
    if (e.kind != EdgeKind::NormalChange) continue;
    if (crease.distance(e.point) < 0.08f) ++onCrease;
    else ++offCrease;
  }
  EXPECT_GE(onCrease, 6);
  EXPECT_LE(offCrease, 6);
}

TEST(RingEdges, WorksWithoutARingChannelAndOnShuffledPoints) {
  const auto scene = test::sparseBoxScene();
  PointCloud withRing = test::spinningScan(scene, test::vlp16Elevations(), 0.2f, 0.01f);
  PointCloud noRing = withRing;
  noRing.ring.clear();
  const auto a = extractRingEdges(withRing), b = extractRingEdges(noRing);
  EXPECT_TRUE(b.rings_estimated);
  EXPECT_EQ(b.rings, 16);
  // Rings from the scan order can misplace a point at the azimuth seam (behind the sensor): a few extra edges.
  EXPECT_NEAR(double(b.edges.size()), double(a.edges.size()), 5.0);
  // Shuffled: scan order is lost, elevation clustering must recover the rings.
  std::vector<std::size_t> perm(noRing.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(9));
  const PointCloud shuffled = noRing.select(perm);
  const auto c = extractRingEdges(shuffled);
  EXPECT_EQ(c.rings, 16);
  EXPECT_EQ(c.discontinuities, a.discontinuities);
}

// Three scans of a rig that stood still, merged, each firing a little later than the last: most gaps along a ring
// are then a fraction of its step, between one scan's point and the next's. Taken as a high quantile of the gaps,
// the ring's step is still the scan's and the silhouettes are found about as often as in one scan; taken as their
// median, a fraction of it, it leaves few neighbours (no edge at all on a simulated map of three still sweeps).
TEST(RingEdges, MergedScansOfAStillRigKeepTheirDiscontinuities) {
  const auto scene = test::sparseBoxScene();
  const PointCloud one = test::spinningScan(scene, test::vlp16Elevations(), 0.2f, 0.01f, 2);
  PointCloud merged = one;
  merged.append(test::spinningScan(scene, test::vlp16Elevations(), 0.2f, 0.01f, 3, true, 0.01f));
  merged.append(test::spinningScan(scene, test::vlp16Elevations(), 0.2f, 0.01f, 4, true, 0.02f));
  RingEdgeOptions still;
  still.step_quantile = 0.9f;
  const RingEdges single = extractRingEdges(one), all = extractRingEdges(merged, still);
  ASSERT_GT(single.discontinuities, 10u);
  EXPECT_GE(all.discontinuities, single.discontinuities * 4 / 5);
  EXPECT_LE(all.discontinuities, 4 * single.discontinuities);
  EXPECT_LT(extractRingEdges(merged).discontinuities, all.discontinuities);
}

TEST(RingEstimation, RecoversTheBeamsByScanOrderAndByElevation) {
  const test::BoxScene scene;
  const PointCloud cloud = test::spinningScan(scene, test::hdl64Elevations(), 0.17f, 0.01f, 3);
  PointCloud bare = cloud;
  bare.ring.clear();
  const auto byOrder = estimateRings(bare);
  EXPECT_EQ(byOrder.method, "scan order");
  EXPECT_EQ(byOrder.count, 64);
  RingEstimationOptions elevationOnly;
  elevationOnly.try_scan_order = false;
  const auto byElevation = estimateRings(bare, elevationOnly);
  EXPECT_EQ(byElevation.method, "elevation clusters");
  EXPECT_EQ(byElevation.count, 64);
  // hdl64Elevations() runs from the top beam down; estimated rings count from the lowest up.
  std::size_t agreeOrder = 0, agreeElevation = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    agreeOrder += byOrder.ring[i] == 63 - cloud.ring[i];
    agreeElevation += byElevation.ring[i] == 63 - cloud.ring[i];
  }
  EXPECT_GT(agreeOrder, 0.99 * cloud.size());  // a seam point may go to the previous ring
  EXPECT_GT(agreeElevation, 0.99 * cloud.size());
  EXPECT_EQ(estimateRings(PointCloud{}).count, 0);
}

TEST(RingEdges, FlatFloorHasNoEdges) {
  // A sensor 1.7 m over an endless floor: rings are circles, nothing jumps or bends.
  test::BoxScene scene;
  scene.sensor = {0, 0, 1.7f};
  scene.box_min = scene.box_max = Eigen::Vector3f(100, 100, -5);  // out of the way
  scene.wall_x = 1000.0f;
  const PointCloud cloud = test::spinningScan(scene, test::vlp16Elevations(), 0.2f, 0.01f);
  const auto edges = extractRingEdges(cloud);
  EXPECT_LE(edges.edges.size(), 3u);
}

// An HDL-64-like sweep over an endless floor with a painted line 15 cm wide along x at y = 1.5 m; intensities
// 0.3 (floor) and 0.7 (paint) times `scale`, with 5 % noise, or uniformly random where `foliage`.
PointCloud paintedFloorSweep(float scale, bool foliage = false) {
  test::BoxScene scene;
  scene.sensor = {0, 0, 1.7f};
  scene.box_min = scene.box_max = Eigen::Vector3f(100, 100, -5);
  scene.wall_x = 1000.0f;
  PointCloud cloud = test::spinningScan(scene, test::hdl64Elevations(), 0.2f, 0.01f);
  std::mt19937 gen(5);
  std::normal_distribution<float> noise(1.0f, 0.05f);
  std::uniform_real_distribution<float> random(0.1f, 0.5f);
  for (const auto& p : cloud.points) {
    const bool paint = std::abs(p.y() - 1.5f) < 0.075f;
    cloud.intensity.push_back(scale * (foliage ? random(gen) : (paint ? 0.7f : 0.3f) * noise(gen)));
  }
  return cloud;
}

TEST(RingEdges, IntensityStepsOutlineThePaintOnAnyIntensityScale) {
  RingEdgeOptions options;
  options.intensity_changes = true;
  for (const float scale : {1.0f, 255.0f}) {
    const RingEdges edges = extractRingEdges(paintedFloorSweep(scale), options);
    int on_outline = 0, along_line = 0, elsewhere = 0;
    for (const auto& e : edges.edges) {
      if (e.kind != EdgeKind::IntensityChange) continue;
      const float off = std::min(std::abs(e.point.y() - 1.425f), std::abs(e.point.y() - 1.575f));
      if (off > 0.03f) {
        ++elsewhere;
        continue;
      }
      ++on_outline;
      if (e.hasDirection() && std::abs(e.direction.x()) > kCos10) ++along_line;
    }
    // Rings within about 16 m of the sensor have 4 points on the paint on both sides of it, ahead and behind.
    EXPECT_GE(on_outline, 100) << "scale " << scale;
    EXPECT_GE(along_line, on_outline * 8 / 10) << "scale " << scale;
    EXPECT_LE(elsewhere, 2) << "scale " << scale;
    EXPECT_EQ(edges.intensity_changes, std::size_t(on_outline + elsewhere));
  }
}

TEST(RingEdges, NoisyIntensityOrNoneAskedForGivesNoIntensitySteps) {
  RingEdgeOptions options;
  options.intensity_changes = true;
  const PointCloud noisy = paintedFloorSweep(1.0f, true);
  const RingEdges on_noise = extractRingEdges(noisy, options);
  EXPECT_LT(on_noise.intensity_changes, noisy.size() / 200);
  const auto repeated = std::count_if(on_noise.edges.begin(), on_noise.edges.end(), [](const EdgePoint3D& e) {
    return e.kind == EdgeKind::IntensityChange && e.hasDirection();
  });
  EXPECT_LE(repeated, 20) << "steps a neighbouring ring repeats on a noisy surface";
  EXPECT_EQ(extractRingEdges(paintedFloorSweep(1.0f)).intensity_changes, 0u);
}

}  // namespace
}  // namespace raves
