#include "raves/calib/lidar_edges.hpp"

#include <cmath>
#include <numbers>

#include "raves/features/depth_edges.hpp"
#include "raves/features/ring_edges.hpp"

namespace raves {

namespace {

// A spinning LiDAR sees all around; a solid-state one a cone. Ring edges only make sense for the former.
bool looksSpinning(const PointCloud& cloud) {
  if (cloud.hasRing()) return true;
  constexpr int kSectors = 36;
  bool seen[kSectors] = {};
  for (std::size_t i = 0; i < cloud.size(); i += 17) {
    const auto& p = cloud.points[i];
    const double azimuth = std::atan2(p.y(), p.x()) + std::numbers::pi;
    seen[std::min(kSectors - 1, int(azimuth / (2 * std::numbers::pi) * kSectors))] = true;
  }
  int covered = 0;
  for (bool s : seen) covered += s;
  return covered > kSectors * 2 / 3;
}

void append(EdgeCloud& out, const std::vector<EdgePoint3D>& edges) {
  for (const auto& e : edges) {
    if (e.kind == EdgeKind::Shadow) continue;
    out.points.push_back(e.point);
    out.directions.push_back(e.hasDirection() ? e.direction : Eigen::Vector3f::Zero());
  }
}

}  // namespace

EdgeCloud extractLidarEdges(const PointCloud& cloud) {
  EdgeCloud edges;
  append(edges, extractDepthEdges(cloud));
  if (looksSpinning(cloud)) append(edges, extractRingEdges(cloud).edges);
  return edges;
}

}  // namespace raves
