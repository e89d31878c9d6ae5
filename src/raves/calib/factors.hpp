#pragma once
// Residual factors of the refinement. Each factor gives its residual and Jacobian rows with respect to the
// left perturbation d = [rotation, translation] of T_camera_lidar (T <- exp(d) T); the distribution analysis
// reads the rows and the optimiser weights and sums them. For p_c = R p + t and the camera's 2x3 Jacobian
// J_pi: d(pixel)/d(rotation) = -J_pi [p_c]x and d(pixel)/d(translation) = J_pi.
#include <Eigen/Geometry>
#include <optional>

#include "raves/core/camera.hpp"

namespace raves {

using Matrix26d = Eigen::Matrix<double, 2, 6>;

/// Which kind of evidence a factor comes from (the paper's three feature types).
enum class FeatureKind { IntensityPoint, IntensityLine, DepthEdge };
const char* featureKindName(FeatureKind kind);

/// A linearised factor: `rows` (1 or 2) residuals in pixels and their Jacobian rows.
struct Linearization {
  int rows = 0;
  Eigen::Vector2d residual = Eigen::Vector2d::Zero();
  Matrix26d jacobian = Matrix26d::Zero();
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< where the LiDAR point projects
};

/// Point reprojection: a LiDAR point matched to an image point; residual = pi(T p) - q (2 rows).
struct PointFactor {
  Eigen::Vector3d p_lidar;
  Eigen::Vector2d q_image;
  FeatureKind kind = FeatureKind::IntensityPoint;
  int pair = 0;  ///< the (cloud, image) pair it comes from, when several are calibrated together

  std::optional<Linearization> linearize(const CameraModel& camera, const Eigen::Isometry3d& T_camera_lidar) const;
};

/// Point-to-line (the paper's Eq. 1): residual = n^T (pi(T p) - q) for an image line through q with unit
/// normal n (1 row). Used for intensity lines and for depth-continuous edges.
struct LineFactor {
  Eigen::Vector3d p_lidar;
  Eigen::Vector2d q_image;
  Eigen::Vector2d n_image;
  FeatureKind kind = FeatureKind::DepthEdge;
  int pair = 0;  ///< the (cloud, image) pair it comes from, when several are calibrated together

  std::optional<Linearization> linearize(const CameraModel& camera, const Eigen::Isometry3d& T_camera_lidar) const;
};

}  // namespace raves
