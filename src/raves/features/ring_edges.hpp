#pragma once
// Edges of a single spinning-LiDAR sweep, found along each ring: depth discontinuities (the near side of a
// range jump is an occlusion boundary, which images as an object outline), sharp bends of the surface, and
// steps of intensity on a continuous surface (paint, print: a sweep's rings are too far apart for the
// rendered intensity image to show them). Directions come from the same kind of edge on the neighbouring rings.
#include <cstdint>
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/features/edge_point.hpp"
#include "raves/features/ring_estimation.hpp"

namespace raves {

struct RingEdgeOptions {
  /// A range jump between azimuth neighbours is a discontinuity when it exceeds
  /// max(min_jump, jump_ratio * nearer range). 10% separates a person or box from the wall behind it
  /// indoors (0.5 m at 3 m) and a car from a facade outdoors, while a surface seen at a grazing angle of
  /// more than ~2 degrees stays continuous; 0.2 m is well above the range noise.
  float jump_ratio = 0.1f;
  float min_jump = 0.2f;
  /// Neighbours farther apart in azimuth than this many times the ring's azimuth step are not neighbours (a
  /// missing return, e.g. sky or glass, in between).
  float max_gap_steps = 4.0f;
  /// The ring's step is this quantile of its gaps between azimuth neighbours: the median for one sweep; for
  /// scans of a rig that stood still, merged, whose points fall between each other's (most gaps a fraction of
  /// the step), a high one (0.9), which their interleaving does not shrink.
  float step_quantile = 0.5f;
  /// The near point must have a continuous neighbour on its own side (rejects isolated returns and the
  /// mixed "veil" points LiDARs produce between a foreground edge and the background).
  bool require_near_support = true;
  /// Report surface bends (creases) as NormalChange edges.
  bool normal_changes = true;
  /// Crease: the bend between the chords to the points `crease_baseline` m (at least 3 steps) on either side
  /// exceeds this angle. 0.2 m keeps the chord angle noise of 1-2 cm range noise below ~10 degrees.
  float crease_angle_deg = 35.0f;
  float crease_baseline = 0.2f;
  int crease_max_steps = 40;
  /// Report intensity steps as IntensityChange edges: between azimuth neighbours on a continuous surface where
  /// the median intensities of the four points on either side differ by at least `intensity_contrast` of their
  /// sum (0.2: one is 1.5 times the other, on any intensity scale) and each side's four span at most
  /// `intensity_flatness` of the step (so a noisy surface, foliage, is no edge). Needs the cloud's intensity.
  bool intensity_changes = false;
  float intensity_contrast = 0.2f;
  float intensity_flatness = 0.5f;
  /// Also return the far ("shadow") side of each jump, in RingEdges::shadows.
  bool shadows = false;
  /// Points nearer than this (m, the sensor body and the car) or farther (<= 0: no limit) are ignored.
  float min_range = 1.0f;
  float max_range = 0.0f;
  /// Direction search: an edge of the same kind and side on an adjacent ring within
  /// max(direction_radius_abs, direction_radius_rel * range) m. 0.06 * range spans a 2-degree ring gap
  /// (VLP-16) with room for the silhouette's slant; 0.3 m covers close objects.
  float direction_radius_abs = 0.3f;
  float direction_radius_rel = 0.06f;
  /// How rings are estimated when the cloud has no ring channel.
  RingEstimationOptions ring_estimation;
};

struct RingEdges {
  std::vector<EdgePoint3D> edges;    ///< DepthDiscontinuity, NormalChange and IntensityChange points (source_index set)
  std::vector<EdgePoint3D> shadows;  ///< far sides of the jumps (kind Shadow), when asked for
  int rings = 0;
  bool rings_estimated = false;
  std::size_t discontinuities = 0, creases = 0, intensity_changes = 0, with_direction = 0;
};

/// Ring-wise edges of one sweep. Uses cloud.ring when present, else estimateRings().
RingEdges extractRingEdges(const PointCloud& cloud, const RingEdgeOptions& options = {});

}  // namespace raves
