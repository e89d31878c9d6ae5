#include <cmath>
#include <numbers>

#include "raves/core/camera.hpp"

namespace raves {

std::optional<Eigen::Vector2d> EquirectangularCamera::project(const Eigen::Vector3d& p, Matrix23d* jacobian) const {
  const double n2 = p.squaredNorm();
  const double h2 = p.x() * p.x() + p.z() * p.z();
  if (n2 < 1e-18 || h2 < 1e-18) return std::nullopt;  // the poles have no longitude
  const double n = std::sqrt(n2), h = std::sqrt(h2);
  const double lon = std::atan2(p.x(), p.z());
  const double lat = std::asin(std::clamp(p.y() / n, -1.0, 1.0));
  const double su = width_ / (2 * std::numbers::pi), sv = height_ / std::numbers::pi;
  if (jacobian) {
    // d lon = (z dx - x dz) / h^2;  d lat = (h^2 dy - y (x dx + z dz)) / (n^2 h)
    jacobian->row(0) << su * p.z() / h2, 0.0, -su * p.x() / h2;
    jacobian->row(1) << -sv * p.y() * p.x() / (n2 * h), sv * h / n2, -sv * p.y() * p.z() / (n2 * h);
  }
  return Eigen::Vector2d(su * (lon + std::numbers::pi) - 0.5, sv * (lat + std::numbers::pi / 2) - 0.5);
}

std::optional<Eigen::Vector3d> EquirectangularCamera::unproject(const Eigen::Vector2d& pixel) const {
  const double lon = (pixel.x() + 0.5) * 2 * std::numbers::pi / width_ - std::numbers::pi;
  const double lat = (pixel.y() + 0.5) * std::numbers::pi / height_ - std::numbers::pi / 2;
  if (std::abs(lat) > std::numbers::pi / 2) return std::nullopt;
  return Eigen::Vector3d(std::cos(lat) * std::sin(lon), std::sin(lat), std::cos(lat) * std::cos(lon));
}

std::unique_ptr<CameraModel> EquirectangularCamera::scaled(double s) const {
  return std::make_unique<EquirectangularCamera>(int(std::lround(width_ * s)), int(std::lround(height_ * s)));
}

}  // namespace raves
