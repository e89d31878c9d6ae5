#include "raves/calib/edge_association.hpp"

#include <cmath>

#include "raves/core/transform.hpp"
#include "raves/features/edge_index.hpp"

namespace raves {

std::vector<LineFactor> associateEdges(const EdgeCloud& edges, FeatureKind kind, const EdgeIndex& image_edges,
                                       const CameraModel& camera, const Eigen::Isometry3d& T,
                                       const AssociationOptions& options) {
  EdgeLineFitOptions fit;
  fit.k = options.neighbours;
  fit.radius = options.radius_px;
  fit.min_count = std::min(options.neighbours, 4);
  const double cos_max = std::cos(options.max_angle_deg * kDegToRad);
  std::vector<LineFactor> factors;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Eigen::Vector3d p = edges.points[i].cast<double>();
    const Eigen::Vector3d pc = T * p;
    const auto px = camera.project(pc);
    if (!px || !camera.inImage(*px)) continue;
    const auto line = image_edges.fitLine(px->cast<float>(), fit);
    if (!line) continue;
    const Eigen::Vector3f& d = edges.directions[i];
    if (d.squaredNorm() > 0.25f) {
      const auto px2 = camera.project(pc + 0.02 * pc.norm() * (T.rotation() * d.cast<double>()));
      if (px2) {
        const Eigen::Vector2d dir = (*px2 - *px).normalized();
        if (std::abs(dir.dot(line->direction.cast<double>())) < cos_max) continue;
      }
    }
    factors.push_back({p, line->point.cast<double>(), line->normal.cast<double>(), kind});
  }
  return factors;
}

}  // namespace raves
