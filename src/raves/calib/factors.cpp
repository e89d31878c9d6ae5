#include "raves/calib/factors.hpp"

#include "raves/core/transform.hpp"

namespace raves {

const char* featureKindName(FeatureKind kind) {
  switch (kind) {
    case FeatureKind::IntensityPoint: return "intensity_point";
    case FeatureKind::IntensityLine: return "intensity_line";
    case FeatureKind::DepthEdge: return "depth_edge";
  }
  return "unknown";
}

namespace {
// Pixel of the LiDAR point and its 2x6 Jacobian with respect to the left perturbation.
std::optional<std::pair<Eigen::Vector2d, Matrix26d>> projectWithJacobian(const CameraModel& camera,
                                                                          const Eigen::Isometry3d& T,
                                                                          const Eigen::Vector3d& p_lidar) {
  const Eigen::Vector3d p_c = T * p_lidar;
  Matrix23d J_pi;
  const auto pixel = camera.project(p_c, &J_pi);
  if (!pixel) return std::nullopt;
  Matrix26d J;
  J.leftCols<3>() = -J_pi * hat(p_c);
  J.rightCols<3>() = J_pi;
  return std::make_pair(*pixel, J);
}
}  // namespace

std::optional<Linearization> PointFactor::linearize(const CameraModel& camera, const Eigen::Isometry3d& T) const {
  const auto projected = projectWithJacobian(camera, T, p_lidar);
  if (!projected) return std::nullopt;
  Linearization out;
  out.rows = 2;
  out.pixel = projected->first;
  out.residual = projected->first - q_image;
  out.jacobian = projected->second;
  return out;
}

std::optional<Linearization> LineFactor::linearize(const CameraModel& camera, const Eigen::Isometry3d& T) const {
  const auto projected = projectWithJacobian(camera, T, p_lidar);
  if (!projected) return std::nullopt;
  Linearization out;
  out.rows = 1;
  out.pixel = projected->first;
  out.residual[0] = n_image.dot(projected->first - q_image);
  out.jacobian.row(0) = n_image.transpose() * projected->second;
  return out;
}

}  // namespace raves
