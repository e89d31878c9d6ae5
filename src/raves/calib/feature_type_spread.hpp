#pragma once
// How far the feature types disagree about the pose. The Hessian's covariance sees only the scatter of the
// edge points about their lines, so it claims hundredths of a degree even where one feature type (plane
// intersections fitted to a few rings, say) pulls the rotation a degree away from another: the errors on real
// sweeps are biases, not noise. Refining on each type alone from the result shows that pull.
#include <optional>
#include <vector>

#include "raves/calib/refine_edges.hpp"

namespace raves {

struct FeatureTypeSpreadOptions {
  /// A type is refined alone when at least this many of its factors are active at the result (a sparse sweep's
  /// ring edges give 40-70); fewer fit noise.
  std::size_t min_active_factors = 30;
};

/// Per axis ([rotation rad, translation m], camera frame, as the covariance), the largest absolute difference
/// between `T_camera_lidar` and a refinement from it at full resolution on one edge group alone (group k of
/// every pair at once) together with `anchor`: point matches that pin what one edge type alone would leave
/// loose, so that the spread shows disagreement rather than the slide of a weak direction. Nothing when fewer
/// than two groups have enough features to disagree: the pose then has no second type to check it.
std::optional<Vector6d> featureTypeSpread(const std::vector<PairEdges>& pairs,
                                          const Eigen::Isometry3d& T_camera_lidar,
                                          const EdgeRefinementOptions& refinement, const FactorSet& anchor = {},
                                          const FeatureTypeSpreadOptions& options = {});

}  // namespace raves
