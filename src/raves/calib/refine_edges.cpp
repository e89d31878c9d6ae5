#include "raves/calib/refine_edges.hpp"

#include "raves/calib/edge_association.hpp"
#include "raves/features/edge_index.hpp"

namespace raves {

OptimisationResult refineWithEdges(const std::vector<EdgeGroup>& groups, const FactorSet& extra,
                                   const EdgeIndex& image_edges, const CameraModel& camera,
                                   const Eigen::Isometry3d& initial, const EdgeRefinementOptions& options) {
  const double scale = camera.width() / 1000.0;
  OptimisationResult result;
  result.T_camera_lidar = initial;
  for (double radius : options.radii_px) {
    FactorSet factors = extra;
    AssociationOptions association;
    association.radius_px = float(std::max(2.0, radius * scale));
    for (const auto& g : groups) {
      auto lines = associateEdges(*g.edges, g.kind, image_edges, camera, result.T_camera_lidar, association);
      factors.lines.insert(factors.lines.end(), lines.begin(), lines.end());
    }
    if (factors.size() < 12) break;
    OptimiserOptions optimiser = options.optimiser;
    optimiser.huber_px = std::max(1.0, association.radius_px / 4.0);
    result = optimise(factors, camera, result.T_camera_lidar, optimiser);
  }
  return result;
}

}  // namespace raves
