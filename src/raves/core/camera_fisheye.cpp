#include <cmath>
#include <numbers>
#include <stdexcept>

#include "raves/core/camera.hpp"

namespace raves {

FisheyeCamera::FisheyeCamera(int width, int height, double fx, double fy, double cx, double cy, std::vector<double> k,
                             double max_theta_rad)
    : CameraModel(width, height), fx_(fx), fy_(fy), cx_(cx), cy_(cy), k_(std::move(k)) {
  if (k_.empty()) k_.assign(4, 0.0);
  if (k_.size() != 4) throw std::invalid_argument("fisheye distortion needs 4 coefficients, got " + std::to_string(k_.size()));
  if (!(fx > 0 && fy > 0)) throw std::invalid_argument("fisheye focal lengths must be positive");
  // theta_d must grow with theta for the model to be one-to-one: stop at its first turning point.
  max_theta_ = std::numbers::pi - 1e-3;
  for (double t = 0.001; t < std::numbers::pi; t += 0.001) {
    double derivative;
    thetaD(t, &derivative);
    if (derivative <= 0.0) {
      max_theta_ = t - 0.001;
      break;
    }
  }
  if (max_theta_rad > 0.0) max_theta_ = std::min(max_theta_, max_theta_rad);
}

Eigen::Matrix3d FisheyeCamera::K() const {
  Eigen::Matrix3d K;
  K << fx_, 0, cx_, 0, fy_, cy_, 0, 0, 1;
  return K;
}

std::optional<Eigen::Vector2d> FisheyeCamera::project(const Eigen::Vector3d& p, Matrix23d* jacobian) const {
  const double X = p.x(), Y = p.y(), Z = p.z();
  const double rho2 = X * X + Y * Y, rho = std::sqrt(rho2);
  const double theta = std::atan2(rho, Z);
  if (theta > max_theta_ || p.squaredNorm() < 1e-18) return std::nullopt;
  if (rho < 1e-9 * std::abs(Z)) {
    // On the axis: theta_d / rho -> 1 / Z, the pinhole limit.
    if (jacobian) *jacobian << fx_ / Z, 0, -fx_ * X / (Z * Z), 0, fy_ / Z, -fy_ * Y / (Z * Z);
    return Eigen::Vector2d(fx_ * X / Z + cx_, fy_ * Y / Z + cy_);
  }
  double dthetad;
  const double td = thetaD(theta, &dthetad);
  const double s = td / rho;
  if (jacobian) {
    const double n2 = rho2 + Z * Z;
    const Eigen::Vector3d dtheta(Z * X / (rho * n2), Z * Y / (rho * n2), -rho / n2);
    const Eigen::Vector3d drho(X / rho, Y / rho, 0.0);
    const Eigen::Vector3d ds = (dthetad * dtheta * rho - td * drho) / rho2;
    Matrix23d J;
    J.row(0) = X * ds.transpose();
    J.row(1) = Y * ds.transpose();
    J(0, 0) += s;
    J(1, 1) += s;
    J.row(0) *= fx_;
    J.row(1) *= fy_;
    *jacobian = J;
  }
  return Eigen::Vector2d(fx_ * s * X + cx_, fy_ * s * Y + cy_);
}

std::optional<Eigen::Vector3d> FisheyeCamera::unproject(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d xy((pixel.x() - cx_) / fx_, (pixel.y() - cy_) / fy_);
  const double td = xy.norm();
  if (td < 1e-12) return Eigen::Vector3d(0, 0, 1);
  double theta = td;
  for (int it = 0; it < 50; ++it) {  // Newton on thetaD(theta) = td
    double derivative;
    const double f = thetaD(theta, &derivative) - td;
    if (std::abs(f) < 1e-14) break;
    if (derivative <= 0) return std::nullopt;
    theta = std::clamp(theta - f / derivative, 0.0, std::numbers::pi);
  }
  if (theta > max_theta_ || std::abs(thetaD(theta) - td) > 1e-9) return std::nullopt;
  const double s = std::sin(theta) / td;
  return Eigen::Vector3d(xy.x() * s, xy.y() * s, std::cos(theta));
}

std::unique_ptr<CameraModel> FisheyeCamera::scaled(double s) const {
  return std::make_unique<FisheyeCamera>(int(std::lround(width_ * s)), int(std::lround(height_ * s)), fx_ * s, fy_ * s,
                                         (cx_ + 0.5) * s - 0.5, (cy_ + 0.5) * s - 0.5, k_, max_theta_);
}

}  // namespace raves
