#include "raves/calib/lidar_edges.hpp"

#include <cmath>
#include <numbers>

#include "raves/features/depth_edges.hpp"
#include "raves/features/intensity_edges.hpp"
#include "raves/features/ring_edges.hpp"

namespace raves {

namespace {

// A spinning LiDAR sees all around; a solid-state one a cone. Ring edges only make sense for the former (a
// ring channel alone does not tell: rosette scanners number their lines too).
bool looksSpinning(const PointCloud& cloud) {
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

EdgeCloud LidarEdges::all() const {
  EdgeCloud out = depth;
  for (const EdgeCloud* more : {&ring, &intensity}) {
    out.points.insert(out.points.end(), more->points.begin(), more->points.end());
    out.directions.insert(out.directions.end(), more->directions.begin(), more->directions.end());
  }
  return out;
}

EdgeCloud LidarEdges::scoring() const { return ring.size() > 0 ? ring : all(); }

std::vector<EdgeGroup> LidarEdges::groups() const {
  return {{&depth, FeatureKind::DepthEdge}, {&ring, FeatureKind::DepthEdge}, {&intensity, FeatureKind::IntensityLine}};
}

LidarEdges extractLidarEdges(const PointCloud& cloud) {
  LidarEdges edges;
  const bool spinning = looksSpinning(cloud);
  DepthEdgeOptions depth;
  // Dense (solid-state, accumulated) clouds fill small voxels; large voxels then only add false creases on
  // curved surfaces. Single spinning sweeps need them to gather enough points.
  if (!spinning) depth.voxel_sizes = {0.5f, 1.0f};
  append(edges.depth, extractDepthEdges(cloud, depth));
  // A single spinning sweep renders as stripes of rings, whose edges are scan lines, not texture.
  if (spinning) append(edges.ring, extractRingEdges(cloud).edges);
  else append(edges.intensity, extractIntensityEdges(cloud));
  return edges;
}

}  // namespace raves
