#pragma once
// Depth-continuous 3D edges: planes fitted by RANSAC inside voxels, and where two planes of a voxel meet at a
// large enough angle, points sampled along their intersection line where both planes have points nearby
// (after Yuan et al. 2021). Several voxel sizes are tried so that both dense accumulated clouds and single
// sparse sweeps (where a 1 m voxel sees too few rings far away, and too many surfaces close by) give edges.
#include <cstdint>
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/features/edge_point.hpp"

namespace raves {

struct DepthEdgeOptions {
  /// Voxel edge lengths (m), finest first. 0.5 m separates the faces of furniture and boxes indoors and of
  /// cars close by; 1 m is Yuan et al.'s size for dense outdoor clouds; 2 m collects enough rings of a
  /// sparse sweep 10-40 m away. An edge found at a finer size suppresses the same edge at coarser ones.
  std::vector<float> voxel_sizes = {0.5f, 1.0f, 2.0f};
  /// Points within this fraction of the voxel size outside a voxel also take part in its plane fits (so a
  /// plane cut by a voxel face keeps its support); edges are only sampled inside the voxel itself.
  float voxel_margin = 0.25f;
  /// A voxel needs this many points (with the margin) to be searched for planes.
  int min_voxel_points = 24;
  /// A plane needs this many inliers. 10 is ~2-3 ring segments of a VLP-16 in a 0.5 m voxel.
  int min_plane_points = 10;
  /// RANSAC inlier distance: max(absolute, relative * voxel size). 3 cm covers the range noise of spinning
  /// LiDARs (1-3 cm) and of Livox; the relative part tolerates the gentle curvature a large voxel sees.
  float plane_distance_abs = 0.03f;
  float plane_distance_rel = 0.03f;
  /// A plane's inliers must spread at least this fraction of the voxel size in their second direction
  /// (sqrt of the middle eigenvalue): rejects single scan lines, poles and other 1D point sets.
  float min_plane_extent_rel = 0.08f;
  /// Planes are extracted one after another, up to this many per voxel.
  int max_planes = 4;
  int ransac_iterations = 80;
  /// The planes must together explain at least this fraction of the voxel's points. Foliage, grass and
  /// clutter give voxels where a few chance planes explain half the points and their intersections are no
  /// image edges (on KITTI most such edges fell in bushes); man-made corners are explained almost fully.
  float min_explained_fraction = 0.8f;
  /// Two planes make an edge when the angle between them is within [min, max] degrees.
  float min_angle_deg = 30.0f;
  float max_angle_deg = 150.0f;
  /// Spacing of the points sampled along an edge (m). 3 cm gives ~30 residuals per metre of edge, a few
  /// per image pixel of a close edge, without flooding the optimiser with a far one.
  float sample_spacing = 0.03f;
  /// The line is clipped to where both planes were seen: a sample is kept where each plane has inliers
  /// (clear of the other plane) within this distance of the line (max(absolute, relative * voxel size)) ...
  float support_radius_abs = 0.06f;
  float support_radius_rel = 0.2f;
  /// ... at most `support_gap_factor` times that distance along the line from the sample, and inside the
  /// span of those inliers along the line. The factor bridges the gaps between the rings of a sparse sweep
  /// (0.1 m at 3 m for a VLP-16, 0.35 m at 10 m) without letting a line run past a face's end.
  float support_gap_factor = 2.0f;
  /// A coarser-scale sample within this distance (m) of a finer-scale sample of a similar direction is dropped.
  float dedup_radius = 0.1f;
  /// Points farther than this from the sensor origin are ignored (<= 0: no limit).
  float max_range = 0.0f;
  /// RANSAC seed; results do not depend on the thread count.
  std::uint64_t seed = 0x5eed;
};

struct DepthEdgeStats {
  struct Scale {
    float voxel_size = 0.0f;
    std::size_t voxels = 0;        ///< voxels searched (enough points)
    std::size_t planes = 0;        ///< planes accepted
    std::size_t lines = 0;         ///< plane pairs that gave at least one sample
    std::size_t points = 0;        ///< samples kept after de-duplication against finer scales
  };
  std::vector<Scale> scales;
};

/// Depth-continuous edge points (kind PlaneIntersection, unit direction, line_id per plane pair).
/// Deterministic for given options. Throws std::invalid_argument on a non-positive voxel size or spacing.
std::vector<EdgePoint3D> extractDepthEdges(const PointCloud& cloud, const DepthEdgeOptions& options = {},
                                           DepthEdgeStats* stats = nullptr);

}  // namespace raves
