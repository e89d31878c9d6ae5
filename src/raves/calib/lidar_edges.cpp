#include "raves/calib/lidar_edges.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "raves/features/depth_edges.hpp"
#include "raves/features/intensity_edges.hpp"
#include "raves/features/ring_edges.hpp"
#include "raves/features/ring_estimation.hpp"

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

// One sweep samples each ring at a regular azimuth step; a local map or an accumulation interleaves several
// sweeps, whose points fall at arbitrary offsets along a ring, or on top of each other when the rig stood still.
// Told apart by the gaps between azimuth neighbours on a ring, against the ring's step (its 90th-percentile gap,
// which missing returns do not shrink): in one sweep hardly any gap is under a third of the step, with two or
// more sweeps merged about half are or more. A few rings of a real sweep have short gaps too (nuScenes): the
// median ring decides.
bool looksLikeOneSweep(const PointCloud& cloud) {
  const std::vector<std::uint16_t> ring = cloud.hasRing() ? cloud.ring : estimateRings(cloud).ring;
  std::vector<std::vector<float>> azimuths;
  for (std::size_t i = 0; i < cloud.size() && i < ring.size(); ++i) {
    if (ring[i] >= azimuths.size()) azimuths.resize(ring[i] + 1);
    azimuths[ring[i]].push_back(std::atan2(cloud.points[i].y(), cloud.points[i].x()));
  }
  std::vector<float> short_fractions;
  for (auto& a : azimuths) {
    if (a.size() < 200) continue;
    std::sort(a.begin(), a.end());
    std::vector<float> gaps(a.size() - 1);
    for (std::size_t k = 0; k + 1 < a.size(); ++k) gaps[k] = a[k + 1] - a[k];
    std::vector<float> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() * 9 / 10, sorted.end());
    const float step = sorted[sorted.size() * 9 / 10];
    const auto short_gaps = std::count_if(gaps.begin(), gaps.end(), [&](float g) { return g < step / 3; });
    short_fractions.push_back(float(short_gaps) / float(gaps.size()));
  }
  if (short_fractions.empty()) return true;
  std::nth_element(short_fractions.begin(), short_fractions.begin() + short_fractions.size() / 2, short_fractions.end());
  return short_fractions[short_fractions.size() / 2] < 0.3f;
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
  // A local map of a spinning LiDAR sees all around too, but is dense: it is treated as an accumulation.
  const bool one_sweep = looksSpinning(cloud) && looksLikeOneSweep(cloud);
  DepthEdgeOptions depth;
  // Dense (solid-state, accumulated) clouds fill small voxels; large voxels then only add false creases on
  // curved surfaces. Single spinning sweeps need them to gather enough points.
  if (!one_sweep) depth.voxel_sizes = {0.5f, 1.0f};
  append(edges.depth, extractDepthEdges(cloud, depth));
  // A single spinning sweep renders as stripes of rings, whose edges are scan lines, not texture.
  if (one_sweep) append(edges.ring, extractRingEdges(cloud).edges);
  else append(edges.intensity, extractIntensityEdges(cloud));
  return edges;
}

}  // namespace raves
