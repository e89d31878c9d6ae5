#pragma once
// The matcher-free route to a first estimate: score every rotation of a grid over SO(3) (or a ball around a
// given guess), from each of a few camera centres, by edge alignment; keep the distinct best peaks and polish
// each on finer maps. Centres matter: a camera 0.4 m from the LiDAR sees near structure 5-10 degrees away
// from where a shared centre would put it (measured on simulated rooms), more than the search's blur.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "raves/calib/alignment_score.hpp"
#include "raves/features/line_directions.hpp"

namespace raves {

struct RotationCandidate {
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();
  double score = 0.0;
};

struct RotationSearchOptions {
  double grid_step_deg = 6.0;   ///< spacing of the coarse grid (optical-axis directions x roll angles)
  /// Scored instead of the uniform grid when given (their spacing should be about `grid_step_deg`).
  std::vector<Eigen::Matrix3d> rotations;
  int peaks = 16;               ///< distinct peaks kept from the coarse grid
  double min_peak_separation_deg = 12.0;
  /// Only rotations within this angle of `around` (when given).
  std::optional<Eigen::Isometry3d> around;
  double around_radius_deg = 25.0;
  /// Camera centres tried with every rotation: a cubic grid of `centre_step_m` spacing within
  /// `centre_radius_m` of the LiDAR origin (or of `around`'s camera centre); a zero radius tries that one only.
  double centre_radius_m = 0.0;
  double centre_step_m = 0.25;
};

/// Rotations that turn one of the LiDAR's line directions onto one of the image's vanishing directions (either
/// sign), at every `step_deg` about that direction: a one-parameter family per pair.
std::vector<Eigen::Matrix3d> directionAlignedRotations(const std::vector<LineDirection>& lidar,
                                                       const std::vector<LineDirection>& image, double step_deg);

/// The camera centres (LiDAR frame) a search tries.
std::vector<Eigen::Vector3d> centreGrid(const Eigen::Vector3d& middle, double radius_m, double step_m);

/// Rotations of a near-uniform grid over SO(3) with about `step_deg` spacing: optical-axis directions on a
/// Fibonacci sphere times evenly spaced roll angles. Each maps LiDAR axes to camera axes. With `around`, only
/// those within `radius_deg` of it, in the same order: the whole grid at 2 degrees holds 1.9 million rotations,
/// a ball of 25 degrees about 8000.
std::vector<Eigen::Matrix3d> rotationGrid(double step_deg, const std::optional<Eigen::Matrix3d>& around = std::nullopt,
                                          double radius_deg = 180.0);

/// Coarse-to-fine search. `scorers` run from coarse (few pixels, wide blur) to fine; the first scores the
/// grid, the others polish the peaks. Returns the polished candidates, best first.
std::vector<RotationCandidate> searchRotations(const EdgeCloud& edges, const std::vector<const AlignmentScorer*>& scorers,
                                               const RotationSearchOptions& options);

/// Greedy non-maximum suppression by rotation distance: of `best_first` (sorted by score), at most `count`, each
/// at least `min_separation_deg` from every one taken before it.
std::vector<RotationCandidate> distinctPeaks(const std::vector<RotationCandidate>& best_first, int count,
                                             double min_separation_deg);

/// Pattern search over small rotations (and optionally translations) that raises `scorer`'s score. Translation
/// steps never take the camera centre farther than `max_centre_shift_m` from where `start` has it: the score
/// alone would let it wander onto coincidental alignments.
RotationCandidate polishCandidate(const EdgeCloud& edges, const AlignmentScorer& scorer, RotationCandidate start,
                                  double initial_step_deg, double final_step_deg, bool with_translation = false,
                                  double translation_step_m = 0.05, double max_centre_shift_m = 0.2);
/// The same over several pairs of one rig, raising their combined score.
RotationCandidate polishCandidate(const std::vector<ScoredEdges>& pairs, RotationCandidate start,
                                  double initial_step_deg, double final_step_deg, bool with_translation = false,
                                  double translation_step_m = 0.05, double max_centre_shift_m = 0.2);

/// Exhaustive search for the camera centre with the rotation held: every centre of a `step_m` grid within
/// `radius_m` of the start's, then on grids a third as wide around the best, one round per scorer (coarse to
/// fine: the wide grid needs a blur that sees decimetres, the narrow ones the sharp peak), each round followed
/// by a rotation polish; the start itself (polished) wins when it scores better on the last scorer. The
/// score resolves centres the pattern search would walk past.
RotationCandidate searchCentre(const EdgeCloud& edges, const std::vector<const AlignmentScorer*>& scorers,
                               RotationCandidate start, double radius_m, double step_m);
/// The same over several pairs of one rig: `rounds` holds, per round, each pair's edges and scorer.
RotationCandidate searchCentre(const std::vector<std::vector<ScoredEdges>>& rounds, RotationCandidate start,
                               double radius_m, double step_m);

/// searchCentre from several starts: the given one, and the `keep` best distinct centres of a `step_m` grid within
/// `radius_m` of it, each with its rotation first polished on `coarse` (each pair's edges and coarse scorer).
/// Rotation and centre errors trade off (near structure moves as much under a degree of rotation as under
/// decimetres of translation), so a centre searched with a rotation degrees off settles where the two cancel
/// (measured on simulated rooms).
RotationCandidate searchCentreAndRotation(const std::vector<ScoredEdges>& coarse,
                                          const std::vector<std::vector<ScoredEdges>>& rounds, RotationCandidate start,
                                          double radius_m, double step_m, int keep);

}  // namespace raves
