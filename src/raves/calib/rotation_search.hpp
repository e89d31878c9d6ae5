#pragma once
// The matcher-free route to a first rotation: score every rotation of a grid over SO(3) (or a ball around a
// given guess) by edge alignment, keep the distinct best peaks, and polish each on finer maps.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "raves/calib/alignment_score.hpp"

namespace raves {

struct RotationCandidate {
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();
  double score = 0.0;
};

struct RotationSearchOptions {
  double grid_step_deg = 6.0;   ///< spacing of the coarse grid (optical-axis directions x roll angles)
  int peaks = 16;               ///< distinct peaks kept from the coarse grid
  double min_peak_separation_deg = 12.0;
  /// Only rotations within this angle of `around` (when given); the translation of `around` is used throughout.
  std::optional<Eigen::Isometry3d> around;
  double around_radius_deg = 25.0;
};

/// Rotations of a near-uniform grid over SO(3) with about `step_deg` spacing: optical-axis directions on a
/// Fibonacci sphere times evenly spaced roll angles. Each maps LiDAR axes to camera axes.
std::vector<Eigen::Matrix3d> rotationGrid(double step_deg);

/// Coarse-to-fine search. `scorers` run from coarse (few pixels, wide blur) to fine; the first scores the
/// grid, the others polish the peaks. Returns the polished candidates, best first.
std::vector<RotationCandidate> searchRotations(const EdgeCloud& edges, const std::vector<const AlignmentScorer*>& scorers,
                                               const RotationSearchOptions& options);

/// Pattern search over small rotations (and optionally translations) that raises `scorer`'s score.
RotationCandidate polishCandidate(const EdgeCloud& edges, const AlignmentScorer& scorer, RotationCandidate start,
                                  double initial_step_deg, double final_step_deg, bool with_translation = false,
                                  double translation_step_m = 0.05);

}  // namespace raves
