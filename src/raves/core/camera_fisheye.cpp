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
