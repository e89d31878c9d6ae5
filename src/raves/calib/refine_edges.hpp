#pragma once
// Point-to-line refinement over LiDAR edges, coarse to fine: at each level of the image's edge pyramid,
// associate, optimise, re-associate; the coarse levels give a basin of degrees, the finest the precision.
#include <vector>

#include "raves/calib/alignment_score.hpp"
#include "raves/calib/optimiser.hpp"

namespace raves {

class EdgePyramid;

/// One group of 3D edge points and the feature type its factors carry.
struct EdgeGroup {
  const EdgeCloud* edges;
  FeatureKind kind;
};

struct EdgeRefinementOptions {
  /// Association radius at the coarser levels, as a fraction of the level's width (at least 3 px).
  double coarse_radius_fraction = 0.015;
  /// Rounds of association and optimisation per coarser level, at most (fewer once the pose settles); the last
  /// at half the radius. Several are needed to walk off a start 4 degrees and 20 cm away (measured).
  int coarse_rounds = 6;
  /// Coarse levels hold the camera centre: their few pixels cannot see the parallax that fixes the translation,
  /// and wrong pairs walk it off by decimetres from the truth (measured).
  bool coarse_rotation_only = true;
  /// The coarsest level to start from (clamped to the pyramid); 0 refines at full resolution only.
  int start_level = 99;
  /// Radii at full resolution (px at 1000 px image width, scaled with the image). Wide radii gather wrong pairs
  /// that bias the result, so the schedule ends with repeated narrow rounds.
  std::vector<double> fine_radii_px = {12.0, 8.0, 4.0, 2.0, 2.0, 2.0};
  /// Rounds that would move the camera centre farther than this from where `initial` puts it are rejected:
  /// wrong associations can otherwise walk the translation off by metres, where nothing holds it.
  double max_centre_shift_m = 1.0;
  OptimiserOptions optimiser;
};

/// One (cloud, image) pair's edge groups and its image's pyramid.
struct PairEdges {
  std::vector<EdgeGroup> groups;
  const EdgePyramid* pyramid;
};

/// Refines T from `initial`; `extra` (e.g. matched intensity points, in full-resolution pixels) joins the
/// full-resolution rounds unchanged.
OptimisationResult refineWithEdges(const std::vector<EdgeGroup>& groups, const FactorSet& extra,
                                   const EdgePyramid& pyramid, const Eigen::Isometry3d& initial,
                                   const EdgeRefinementOptions& options);
/// The same over several pairs of one rig, all factors in one optimisation: the images come from one camera,
/// so their pyramids share levels and pixel units. Each factor carries its pair's index.
OptimisationResult refineWithEdges(const std::vector<PairEdges>& pairs, const FactorSet& extra,
                                   const Eigen::Isometry3d& initial, const EdgeRefinementOptions& options);

}  // namespace raves
