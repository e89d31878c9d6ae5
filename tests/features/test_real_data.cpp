// Smoke check on a real KITTI HDL-64 sweep (skipped without ../shared/data): both extractors return a
// reasonable number of edges. Counts are printed; timing is not asserted.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>

#include "raves/features/depth_edges.hpp"
#include "raves/features/ring_edges.hpp"
#include "test_support.hpp"

namespace raves {
namespace {

// KITTI .bin: float32 x y z intensity per point (read here so this test does not depend on the io module).
PointCloud readKittiBin(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<float> v;
  float buf[4];
  while (in.read(reinterpret_cast<char*>(buf), sizeof buf)) v.insert(v.end(), buf, buf + 4);
  PointCloud cloud;
  for (std::size_t i = 0; i + 3 < v.size(); i += 4) {
    cloud.points.emplace_back(v[i], v[i + 1], v[i + 2]);
    cloud.intensity.push_back(v[i + 3]);
  }
  return cloud;
}

TEST(RealData, KittiSweepGivesHundredsToThousandsOfEdges) {
  RAVES_REQUIRE_SHARED_DATA(data);
  const auto path = data / "kitti/training/velodyne/000000.bin";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const PointCloud cloud = readKittiBin(path);
  ASSERT_GT(cloud.size(), 50000u);
  const auto t0 = std::chrono::steady_clock::now();
  DepthEdgeStats stats;
  const auto depth = extractDepthEdges(cloud, {}, &stats);
  const auto t1 = std::chrono::steady_clock::now();
  const auto ring = extractRingEdges(cloud);
  const auto t2 = std::chrono::steady_clock::now();
  const auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  std::printf("KITTI 000000: %zu points; depth edges %zu (%.0f ms)", cloud.size(), depth.size(), ms(t0, t1));
  for (const auto& s : stats.scales) std::printf(" [%.1f m: %zu lines, %zu pts]", s.voxel_size, s.lines, s.points);
  std::printf("\n  rings %d (%s), discontinuities %zu, creases %zu, with direction %zu (%.0f ms)\n", ring.rings,
              ring.rings_estimated ? "estimated" : "given", ring.discontinuities, ring.creases, ring.with_direction,
              ms(t1, t2));
  EXPECT_GE(depth.size(), 100u);
  EXPECT_LE(depth.size(), 100000u);
  EXPECT_NEAR(ring.rings, 64, 20);  // estimated from the scan order; some beams split at gaps
  EXPECT_GE(ring.discontinuities, 300u);
  EXPECT_LE(ring.edges.size(), cloud.size() / 5);
}

}  // namespace
}  // namespace raves
