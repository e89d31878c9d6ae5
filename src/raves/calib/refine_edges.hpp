#pragma once
// Point-to-line refinement over LiDAR edges: associate, optimise, re-associate with a shrinking radius.
#include <vector>

#include "raves/calib/alignment_score.hpp"
#include "raves/calib/optimiser.hpp"

namespace raves {

class EdgeIndex;

/// One group of 3D edge points and the feature type its factors carry.
struct EdgeGroup {
  const EdgeCloud* edges;
  FeatureKind kind;
};

struct EdgeRefinementOptions {
  /// Association radii (px at 1000 px image width; scaled with the image), one optimisation each. Wide radii
  /// gather wrong pairs that bias the result (measured: 0.4 deg from the truth at 16 px), so the schedule ends
  /// with repeated narrow rounds.
  std::vector<double> radii_px = {8.0, 4.0, 2.0, 2.0, 2.0};
  OptimiserOptions optimiser;
};

/// Refines T from `initial`; `extra` (e.g. matched intensity points) joins every round unchanged.
OptimisationResult refineWithEdges(const std::vector<EdgeGroup>& groups, const FactorSet& extra,
                                   const EdgeIndex& image_edges, const CameraModel& camera,
                                   const Eigen::Isometry3d& initial, const EdgeRefinementOptions& options);

}  // namespace raves
