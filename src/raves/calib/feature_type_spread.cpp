#include "raves/calib/feature_type_spread.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace raves {

std::optional<Vector6d> featureTypeSpread(const std::vector<PairEdges>& pairs, const Eigen::Isometry3d& T,
                                          const EdgeRefinementOptions& refinement, const FactorSet& anchor,
                                          const FeatureTypeSpreadOptions& options) {
  EdgeRefinementOptions alone = refinement;
  alone.start_level = 0;  // the result is already in the basin; coarse levels would add their own bias
  std::size_t group_count = 0;
  for (const auto& p : pairs) group_count = std::max(group_count, p.groups.size());
  // Each type refined alone, the types side by side.
  std::vector<std::optional<Vector6d>> differences(group_count);
  tbb::parallel_for(std::size_t(0), group_count, [&](std::size_t g) {
    std::vector<PairEdges> one_type;
    for (const auto& p : pairs)
      if (g < p.groups.size() && p.groups[g].edges->size() > 0) one_type.push_back({{p.groups[g]}, p.pyramid});
    if (one_type.empty()) return;
    const OptimisationResult r = refineWithEdges(one_type, anchor, T, alone);
    const auto active_edges = std::count_if(r.kinds.begin(), r.kinds.end(),
                                            [](FeatureKind k) { return k != FeatureKind::IntensityPoint; });
    if (std::size_t(active_edges) < options.min_active_factors) return;
    const Eigen::Vector3d rotation = logSO3(r.T_camera_lidar.rotation() * T.rotation().transpose());
    const Eigen::Vector3d translation = r.T_camera_lidar.translation() - T.translation();
    differences[g] = (Vector6d() << rotation, translation).finished();
  });
  Vector6d spread = Vector6d::Zero();
  int refined_types = 0;
  for (const auto& difference : differences) {
    if (!difference) continue;
    ++refined_types;
    spread = spread.cwiseMax(difference->cwiseAbs());
  }
  if (refined_types < 2) return std::nullopt;
  return spread;
}

}  // namespace raves
