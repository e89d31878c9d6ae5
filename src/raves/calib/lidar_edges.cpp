#include "raves/calib/lidar_edges.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "raves/features/depth_edges.hpp"
#include "raves/features/intensity_edges.hpp"
#include "raves/features/ring_edges.hpp"
#include "raves/features/ring_estimation.hpp"
#include "raves/features/sensor_origin.hpp"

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

// Whether the rings' cones meet at the origin (sensor_origin.hpp): one viewpoint, as in one sweep or scans of a
// rig that stood still, and unlike a moving rig's local map (1.8-2.4 deg of scatter about the best cones on
// simulated ones, 0.0-0.2 deg for sweeps).
bool ringsSeenFromTheOrigin(const PointCloud& cloud) {
  const SensorOriginOptions options;
  const auto fit = fitSpinningOrigin(cloud, options);
  return fit && fit->scatter_deg < options.max_scatter_deg && fit->position.norm() < options.min_offset_m;
}

// Fewer ring edges than this along the rings of merged scans: their order along the rings is lost (a local map
// of a rig that stood still keeps no ring channel), and they are treated as a dense cloud.
constexpr std::size_t kMinRingEdges = 200;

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
  // A local map of a spinning LiDAR sees all around too, but is dense: it is treated as an accumulation. Scans of
  // a rig that stood still are not when their rings stay rings, seen from one point, with ring edges along them
  // (measured on a simulated HDL-64 outdoor scene from a 2-degree guess, two scans merged: 0.11 deg / 2.4 cm as
  // one sweep, 3.4 deg / 38 cm as a dense cloud; one scan alone 0.14 deg / 2.0 cm; with no guess, three still
  // sweeps of seeds 7100-7108: 2 of 9 right instead of none).
  const bool spinning = looksSpinning(cloud);
  bool one_sweep = spinning && looksLikeOneSweep(cloud);
  if (one_sweep) {
    append(edges.ring, extractRingEdges(cloud).edges);
  } else if (spinning && ringsSeenFromTheOrigin(cloud)) {
    RingEdgeOptions merged;
    merged.step_quantile = 0.9f;
    const std::vector<EdgePoint3D> along_rings = extractRingEdges(cloud, merged).edges;
    one_sweep = along_rings.size() >= kMinRingEdges;
    if (one_sweep) append(edges.ring, along_rings);
  }
  DepthEdgeOptions depth;
  // Dense (solid-state, accumulated) clouds fill small voxels; large voxels then only add false creases on
  // curved surfaces. Single spinning sweeps need them to gather enough points.
  if (!one_sweep) depth.voxel_sizes = {0.5f, 1.0f};
  append(edges.depth, extractDepthEdges(cloud, depth));
  // A single spinning sweep renders as stripes of rings, whose edges are scan lines, not texture. A map of one
  // needs its own settings (20 simulated maps: 11 right instead of 5, 12 held out: 8 instead of 6; on dense
  // solid-state scans the same settings lost 2 of 15 right answers, and 2 of 7 held out).
  if (!one_sweep)
    append(edges.intensity,
           extractIntensityEdges(cloud, spinning ? IntensityEdgeOptions::spinningMap() : IntensityEdgeOptions{}));
  return edges;
}

}  // namespace raves
