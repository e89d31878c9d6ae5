#pragma once
// How well the alignment itself pins the camera centre: along each camera axis, how far the centre can move,
// with the rotation re-fitted, before the alignment score falls clearly below its best. Edge points along a
// line are far from independent, so the Hessian's covariance claims millimetres even where a far scene lets
// the translation slide by decimetres with the rotation compensating; this profile measures the slide.
#include <Eigen/Core>
#include <vector>

#include "raves/calib/alignment_score.hpp"
#include "raves/calib/optimiser.hpp"

namespace raves {

struct TranslationProfileOptions {
  double kept_fraction = 0.95;  ///< a move is indistinguishable while the score stays above this share of the best
  double first_step_m = 0.02;   ///< moves tried double from this ...
  double max_shift_m = 1.0;     ///< ... up to this
};

/// Per camera axis (x, y, z), the largest move either way that keeps the score above the kept fraction
/// (`max_shift_m` when even that does).
Eigen::Vector3d indistinguishableShifts(const EdgeCloud& edges, const AlignmentScorer& scorer,
                                        const Eigen::Isometry3d& T_camera_lidar,
                                        const TranslationProfileOptions& options = {});
/// The same over several pairs of one rig, by their combined score.
Eigen::Vector3d indistinguishableShifts(const std::vector<ScoredEdges>& pairs, const Eigen::Isometry3d& T_camera_lidar,
                                        const TranslationProfileOptions& options = {});

/// The same for point matches (their factors' points): a move is indistinguishable while, with the rotation
/// re-fitted to the points, the kept fraction of the matches within `max_px` at T stay within it. Near matches pin
/// the centre where edges of a far or flat scene let it slide.
Eigen::Vector3d indistinguishableShifts(const FactorSet& matches, const CameraModel& camera,
                                        const Eigen::Isometry3d& T_camera_lidar, double max_px,
                                        const TranslationProfileOptions& options = {});

}  // namespace raves
