#include "raves/calib/uncertainty.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace raves {

std::string describeCameraDirection(const Eigen::Vector3d& d) {
  static const char* names[3] = {"x (right)", "y (down)", "z (forward)"};
  int axis;
  d.cwiseAbs().maxCoeff(&axis);
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "mostly camera %s, direction [%.2f %.2f %.2f]", names[axis], d.x(), d.y(), d.z());
  return buffer;
}

Matrix6d widenedCovariance(const Matrix6d& covariance, const Vector6d& spread, const Eigen::Vector3d& slides) {
  Vector6d widen = Vector6d::Ones();
  for (int k = 0; k < 6; ++k) {
    const double sd = std::sqrt(std::max(covariance(k, k), 1e-12));
    const double floor = k < 3 ? spread[k] : std::max(spread[k], slides[k - 3]);
    widen[k] = std::max(1.0, floor / sd);
  }
  return widen.asDiagonal() * covariance * widen.asDiagonal();
}

std::vector<std::string> weakDirectionWarnings(const Matrix6d& covariance, const UncertaintyThresholds& limits) {
  std::vector<std::string> warnings;
  auto check = [&](const Eigen::Matrix3d& block, double scale, double limit, const char* what, const char* unit) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(block);
    const double sd = std::sqrt(std::max(0.0, eig.eigenvalues()[2])) * scale;
    if (sd <= limit) return;
    char buffer[320];
    std::snprintf(buffer, sizeof buffer, "%s is weakly observed along %s: standard deviation %.3g %s", what,
                  describeCameraDirection(eig.eigenvectors().col(2)).c_str(), sd, unit);
    warnings.emplace_back(buffer);
  };
  check(covariance.topLeftCorner<3, 3>(), kRadToDeg, limits.rotation_deg, "rotation", "deg");
  check(covariance.bottomRightCorner<3, 3>(), 1.0, limits.translation_m, "translation", "m");
  return warnings;
}

}  // namespace raves
