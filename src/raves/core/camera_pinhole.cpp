#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "raves/core/camera.hpp"

namespace raves {

PinholeCamera::PinholeCamera(int width, int height, double fx, double fy, double cx, double cy,
                             std::vector<double> distortion)
    : CameraModel(width, height), fx_(fx), fy_(fy), cx_(cx), cy_(cy), distortion_(std::move(distortion)) {
  const std::size_t n = distortion_.size();
  if (n != 0 && n != 4 && n != 5 && n != 8)
    throw std::invalid_argument("pinhole distortion needs 4, 5 or 8 coefficients, got " + std::to_string(n));
  if (!(fx > 0 && fy > 0)) throw std::invalid_argument("pinhole focal lengths must be positive");
  if (n >= 4) {
    k_[0] = distortion_[0];
    k_[1] = distortion_[1];
    p_[0] = distortion_[2];
    p_[1] = distortion_[3];
  }
  if (n >= 5) k_[2] = distortion_[4];
  if (n == 8) {
    k_[3] = distortion_[5];
    k_[4] = distortion_[6];
    k_[5] = distortion_[7];
  }
  distorted_ = std::any_of(distortion_.begin(), distortion_.end(), [](double d) { return d != 0.0; });
  // The radial map r -> r * radial(r^2) folds back beyond its first turning point; points past it would
  // land on the image a second time, so they are rejected. Search up to r = 10 (84 degrees off-axis).
  max_radius_ = 10.0;
  if (hasDistortion()) {
    for (double r = 0.001; r <= 10.0; r += 0.001) {
      Eigen::Matrix2d J;
      distort({r, 0.0}, &J);
      const double denominator = 1 + k_[3] * r * r + k_[4] * std::pow(r, 4) + k_[5] * std::pow(r, 6);
      if (J(0, 0) <= 0.0 || denominator <= 0.0) {
        max_radius_ = r - 0.001;
        break;
      }
    }
  }
}

Eigen::Matrix3d PinholeCamera::K() const {
  Eigen::Matrix3d K;
  K << fx_, 0, cx_, 0, fy_, cy_, 0, 0, 1;
  return K;
}

std::optional<Eigen::Vector3d> PinholeCamera::unproject(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d target((pixel.x() - cx_) / fx_, (pixel.y() - cy_) / fy_);
  Eigen::Vector2d xy = target;
  if (hasDistortion()) {
    // Newton's method on distort(xy) = target, started at the distorted point itself.
    for (int it = 0; it < 50; ++it) {
      Eigen::Matrix2d J;
      const Eigen::Vector2d residual = distort(xy, &J) - target;
      if (residual.norm() < 1e-12) break;
      xy -= J.inverse() * residual;
      if (!xy.allFinite()) return std::nullopt;
    }
    if ((distort(xy) - target).norm() > 1e-8 || xy.norm() > max_radius_) return std::nullopt;
  }
  return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

std::unique_ptr<CameraModel> PinholeCamera::scaled(double s) const {
  // Pixel centres sit at integer coordinates, so the principal point maps as (c + 0.5) * s - 0.5.
  return std::make_unique<PinholeCamera>(int(std::lround(width_ * s)), int(std::lround(height_ * s)), fx_ * s, fy_ * s,
                                         (cx_ + 0.5) * s - 0.5, (cy_ + 0.5) * s - 0.5, distortion_);
}

}  // namespace raves
