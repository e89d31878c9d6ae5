#include "raves/calib/refine_edges.hpp"

#include <algorithm>

#include "raves/calib/edge_association.hpp"
#include "raves/calib/edge_pyramid.hpp"
#include "raves/core/transform.hpp"

namespace raves {

namespace {

// One round: associate every group of every pair at pyramid level `level` within `radius_px` (level pixels)
// and optimise from `start`. Returns nothing when too few correspondences constrain six degrees of freedom.
std::optional<OptimisationResult> refineRound(const std::vector<PairEdges>& pairs, const FactorSet& extra, int level,
                                              const Eigen::Isometry3d& start, double radius_px,
                                              const OptimiserOptions& base) {
  FactorSet factors = extra;
  AssociationOptions association;
  association.radius_px = float(radius_px);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const EdgeLevel& at = pairs[p].pyramid->level(level);
    for (const auto& g : pairs[p].groups) {
      auto lines = associateEdges(*g.edges, g.kind, at.index, *at.camera, start, association);
      for (auto& line : lines) line.pair = int(p);
      factors.lines.insert(factors.lines.end(), lines.begin(), lines.end());
    }
  }
  if (factors.size() < 12) return std::nullopt;
  OptimiserOptions optimiser = base;
  optimiser.huber_px = std::max(1.0, radius_px / 4.0);
  return optimise(factors, *pairs.front().pyramid->level(level).camera, start, optimiser);
}

Eigen::Vector3d cameraCentre(const Eigen::Isometry3d& T_camera_lidar) { return T_camera_lidar.inverse().translation(); }

}  // namespace

OptimisationResult refineWithEdges(const std::vector<EdgeGroup>& groups, const FactorSet& extra,
                                   const EdgePyramid& pyramid, const Eigen::Isometry3d& initial,
                                   const EdgeRefinementOptions& options) {
  return refineWithEdges({{groups, &pyramid}}, extra, initial, options);
}

OptimisationResult refineWithEdges(const std::vector<PairEdges>& pairs, const FactorSet& extra,
                                   const Eigen::Isometry3d& initial, const EdgeRefinementOptions& options) {
  int levels = pairs.front().pyramid->levels();
  for (const auto& p : pairs) levels = std::min(levels, p.pyramid->levels());
  OptimisationResult result;
  result.T_camera_lidar = initial;
  const Eigen::Vector3d start_centre = cameraCentre(initial);
  auto withinReach = [&](const OptimisationResult& r) {
    return (cameraCentre(r.T_camera_lidar) - start_centre).norm() <= options.max_centre_shift_m;
  };
  for (int l = std::min(options.start_level, levels - 1); l >= 1; --l) {
    const double radius =
        std::max(3.0, options.coarse_radius_fraction * pairs.front().pyramid->level(l).camera->width());
    // Re-associate until the pose settles: a large offset is walked off over several rounds, and the last
    // round, at half the radius, drops the pairs the wide radius gathered by chance.
    for (int k = 0; k < options.coarse_rounds; ++k) {
      const bool last = k + 1 == options.coarse_rounds;
      const Eigen::Isometry3d before = result.T_camera_lidar;
      // Point factors are in full-resolution pixels: they join at the finest level only.
      OptimiserOptions coarse = options.optimiser;
      coarse.rotation_only = options.coarse_rotation_only;
      auto round = refineRound(pairs, {}, l, before, std::max(2.0, last ? radius / 2 : radius), coarse);
      if (round && withinReach(*round)) result.T_camera_lidar = round->T_camera_lidar;
      if (last) break;
      const Eigen::Isometry3d change = result.T_camera_lidar * before.inverse();
      if (rotationAngleDeg(change.rotation()) < 0.01 && change.translation().norm() < 1e-3) k = options.coarse_rounds - 2;
    }
  }
  const double scale = pairs.front().pyramid->finest().camera->width() / 1000.0;
  for (const double r : options.fine_radii_px) {
    auto round = refineRound(pairs, extra, 0, result.T_camera_lidar, std::max(2.0, r * scale), options.optimiser);
    if (!round || !withinReach(*round)) break;
    result = std::move(*round);
  }
  return result;
}

}  // namespace raves
