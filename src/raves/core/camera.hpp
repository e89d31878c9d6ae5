#pragma once
// Camera models: projection of camera-frame points (x right, y down, z forward) to pixels, unprojection to unit
// bearings, and the analytic 2x3 Jacobian of the pixel with respect to the camera-frame point.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace raves {

using Matrix23d = Eigen::Matrix<double, 2, 3>;

class CameraModel {
 public:
  CameraModel(int width, int height) : width_(width), height_(height) {}
  virtual ~CameraModel() = default;

  int width() const { return width_; }
  int height() const { return height_; }
  /// "pinhole", "fisheye" or "equirectangular".
  virtual std::string name() const = 0;

  /// The pixel of a camera-frame point, or nothing where the model cannot image it (behind the camera,
  /// outside the range where the distortion is one-to-one). The pixel may lie outside the image.
  virtual std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p, Matrix23d* jacobian = nullptr) const = 0;
  /// The unit bearing of a pixel, or nothing where the model has none.
  virtual std::optional<Eigen::Vector3d> unproject(const Eigen::Vector2d& pixel) const = 0;
  /// The same model for an image resized by `scale` in both directions.
  virtual std::unique_ptr<CameraModel> scaled(double scale) const = 0;
  virtual std::unique_ptr<CameraModel> clone() const = 0;

  bool inImage(const Eigen::Vector2d& px, double margin = 0.0) const {
    return px.x() >= margin && px.y() >= margin && px.x() < width_ - margin && px.y() < height_ - margin;
  }

 protected:
  int width_;
  int height_;
};

/// Pinhole with OpenCV's radial-tangential distortion (plumb_bob / rational_polynomial):
/// coefficients k1 k2 p1 p2 [k3 [k4 k5 k6]], in OpenCV's order.
class PinholeCamera final : public CameraModel {
 public:
  PinholeCamera(int width, int height, double fx, double fy, double cx, double cy,
                std::vector<double> distortion = {});

  std::string name() const override { return "pinhole"; }
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p, Matrix23d* jacobian = nullptr) const override;
  std::optional<Eigen::Vector3d> unproject(const Eigen::Vector2d& pixel) const override;
  std::unique_ptr<CameraModel> scaled(double scale) const override;
  std::unique_ptr<CameraModel> clone() const override { return std::make_unique<PinholeCamera>(*this); }

  Eigen::Matrix3d K() const;
  /// The coefficients as given (4, 5 or 8 of them; empty for none).
  const std::vector<double>& distortion() const { return distortion_; }
  bool hasDistortion() const { return distorted_; }
  /// Largest normalised image radius up to which the distortion is one-to-one.
  double maxValidRadius() const { return max_radius_; }

  /// Distorted normalised coordinates of undistorted ones, with the 2x2 Jacobian.
  Eigen::Vector2d distort(const Eigen::Vector2d& xy, Eigen::Matrix2d* jacobian = nullptr) const;

 private:
  double fx_, fy_, cx_, cy_;
  std::vector<double> distortion_;
  double k_[6] = {0, 0, 0, 0, 0, 0};  // k1..k6
  double p_[2] = {0, 0};
  bool distorted_ = false;  // some coefficient is not zero
  double max_radius_;
};

// Defined here so that loops over points through a known pinhole or fisheye camera inline them (the search and
// the verification score millions of projections).
inline Eigen::Vector2d PinholeCamera::distort(const Eigen::Vector2d& xy, Eigen::Matrix2d* jacobian) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double num = 1 + k_[0] * r2 + k_[1] * r4 + k_[2] * r6;
  const double den = 1 + k_[3] * r2 + k_[4] * r4 + k_[5] * r6;
  const double radial = num / den;
  const Eigen::Vector2d out(x * radial + 2 * p_[0] * x * y + p_[1] * (r2 + 2 * x * x),
                            y * radial + p_[0] * (r2 + 2 * y * y) + 2 * p_[1] * x * y);
  if (jacobian) {
    const double dnum = k_[0] + 2 * k_[1] * r2 + 3 * k_[2] * r4;
    const double dden = k_[3] + 2 * k_[4] * r2 + 3 * k_[5] * r4;
    const double dradial = (dnum * den - num * dden) / (den * den);  // d radial / d r2
    (*jacobian)(0, 0) = radial + 2 * x * x * dradial + 2 * p_[0] * y + 6 * p_[1] * x;
    (*jacobian)(0, 1) = 2 * x * y * dradial + 2 * p_[0] * x + 2 * p_[1] * y;
    (*jacobian)(1, 0) = 2 * x * y * dradial + 2 * p_[0] * x + 2 * p_[1] * y;
    (*jacobian)(1, 1) = radial + 2 * y * y * dradial + 6 * p_[0] * y + 2 * p_[1] * x;
  }
  return out;
}

inline std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& p, Matrix23d* jacobian) const {
  if (!(p.z() > 1e-9)) return std::nullopt;
  const double iz = 1.0 / p.z();
  const Eigen::Vector2d xy(p.x() * iz, p.y() * iz);
  if (xy.squaredNorm() > max_radius_ * max_radius_) return std::nullopt;
  // Rectified images (KITTI, nuScenes) have no distortion: the polynomial would return xy and an identity
  // Jacobian, at a tenth of the processor's time on such a pair.
  Eigen::Matrix2d Jd;
  const Eigen::Vector2d d = distorted_ ? distort(xy, jacobian ? &Jd : nullptr) : xy;
  if (jacobian) {
    Matrix23d Jxy;
    Jxy << iz, 0, -xy.x() * iz, 0, iz, -xy.y() * iz;
    const Eigen::Matrix2d F = Eigen::Vector2d(fx_, fy_).asDiagonal();
    *jacobian = distorted_ ? Matrix23d(F * Jd * Jxy) : Matrix23d(F * Jxy);
  }
  return Eigen::Vector2d(fx_ * d.x() + cx_, fy_ * d.y() + cy_);
}

/// OpenCV's fisheye (equidistant) model, theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8),
/// extended beyond 90 degrees off-axis (theta measured from the optical axis, so points with z <= 0 still image).
class FisheyeCamera final : public CameraModel {
 public:
  FisheyeCamera(int width, int height, double fx, double fy, double cx, double cy, std::vector<double> k = {},
                double max_theta_rad = 0.0 /* 0: as far as the model is one-to-one, at most pi */);

  std::string name() const override { return "fisheye"; }
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p, Matrix23d* jacobian = nullptr) const override;
  std::optional<Eigen::Vector3d> unproject(const Eigen::Vector2d& pixel) const override;
  std::unique_ptr<CameraModel> scaled(double scale) const override;
  std::unique_ptr<CameraModel> clone() const override { return std::make_unique<FisheyeCamera>(*this); }

  Eigen::Matrix3d K() const;
  const std::vector<double>& distortion() const { return k_; }
  double maxTheta() const { return max_theta_; }

  /// The factor s of a camera-frame point (x, y, z) at `rho` = |(x, y)| off the axis, whose pixel is
  /// pixel(s, x, y); nothing beyond the model's reach. It depends on the angle off the axis alone, which every
  /// roll about the axis keeps.
  std::optional<double> offAxisScale(double rho, double z) const;
  Eigen::Vector2d pixel(double scale, double x, double y) const {
    return {fx_ * scale * x + cx_, fy_ * scale * y + cy_};
  }

 private:
  double thetaD(double theta, double* derivative = nullptr) const;
  double fx_, fy_, cx_, cy_;
  std::vector<double> k_;
  double max_theta_;
};

inline double FisheyeCamera::thetaD(double theta, double* derivative) const {
  const double t2 = theta * theta, t4 = t2 * t2, t6 = t4 * t2, t8 = t4 * t4;
  if (derivative) *derivative = 1 + 3 * k_[0] * t2 + 5 * k_[1] * t4 + 7 * k_[2] * t6 + 9 * k_[3] * t8;
  return theta * (1 + k_[0] * t2 + k_[1] * t4 + k_[2] * t6 + k_[3] * t8);
}

inline std::optional<Eigen::Vector2d> FisheyeCamera::project(const Eigen::Vector3d& p, Matrix23d* jacobian) const {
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

inline std::optional<double> FisheyeCamera::offAxisScale(double rho, double z) const {
  const double theta = std::atan2(rho, z);
  if (theta > max_theta_ || (rho == 0 && z <= 0)) return std::nullopt;
  // On the axis theta_d / rho -> 1 / z, the pinhole limit.
  return rho < 1e-9 * std::abs(z) ? 1.0 / z : thetaD(theta) / rho;
}

/// Equirectangular (360 x 180 degrees): u grows with longitude atan2(x, z), v with latitude asin(y / |p|).
class EquirectangularCamera final : public CameraModel {
 public:
  EquirectangularCamera(int width, int height) : CameraModel(width, height) {}

  std::string name() const override { return "equirectangular"; }
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p, Matrix23d* jacobian = nullptr) const override;
  std::optional<Eigen::Vector3d> unproject(const Eigen::Vector2d& pixel) const override;
  std::unique_ptr<CameraModel> scaled(double scale) const override;
  std::unique_ptr<CameraModel> clone() const override { return std::make_unique<EquirectangularCamera>(*this); }
};

}  // namespace raves
