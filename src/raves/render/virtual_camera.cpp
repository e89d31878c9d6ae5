#include "raves/render/virtual_camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "raves/core/transform.hpp"

namespace raves {
namespace {

Eigen::Vector3d horizonDirection(double azimuth_deg) {
  return {std::cos(azimuth_deg * kDegToRad), std::sin(azimuth_deg * kDegToRad), 0.0};
}

Eigen::Isometry3d rotationOnly(const Eigen::Matrix3d& R) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  return T;
}

}  // namespace

Eigen::Matrix3d lookAlong(const Eigen::Vector3d& direction_lidar) {
  if (!(direction_lidar.norm() > 0)) throw std::invalid_argument("lookAlong: the direction must not be zero");
  const Eigen::Vector3d z = direction_lidar.normalized();
  const Eigen::Vector3d up = std::abs(z.z()) > 0.999 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d y = (z * z.dot(up) - up).normalized();  // image down: -up with its part along z removed
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d R;  // rows: the camera axes in LiDAR coordinates
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = z.transpose();
  return R;
}

VirtualCamera virtualPinhole(const Eigen::Vector3d& direction_lidar, double horizontal_fov_deg, int width, int height) {
  if (!(horizontal_fov_deg > 0 && horizontal_fov_deg < 180) || width <= 0 || height <= 0)
    throw std::invalid_argument("virtualPinhole: the field of view must be in (0, 180) degrees and the size positive");
  const double f = 0.5 * width / std::tan(0.5 * horizontal_fov_deg * kDegToRad);
  return {std::make_unique<PinholeCamera>(width, height, f, f, 0.5 * (width - 1), 0.5 * (height - 1)),
          rotationOnly(lookAlong(direction_lidar))};
}

VirtualCamera virtualEquirectangular(int width, const Eigen::Vector3d& centre_direction_lidar) {
  if (width < 2) throw std::invalid_argument("virtualEquirectangular: the width must be at least 2");
  return {std::make_unique<EquirectangularCamera>(width, width / 2), rotationOnly(lookAlong(centre_direction_lidar))};
}

std::vector<VirtualCamera> horizonViews(int count, int width, int height, double horizontal_fov_deg) {
  if (count < 3) throw std::invalid_argument("horizonViews: at least 3 views are needed to go around");
  const double step = 360.0 / count;
  std::vector<VirtualCamera> views;
  for (int k = 0; k < count; ++k)
    views.push_back(virtualPinhole(horizonDirection(k * step), horizontal_fov_deg > 0 ? horizontal_fov_deg : step,
                                   width, height));
  return views;
}

AzimuthCoverage azimuthCoverage(const PointCloud& cloud) {
  std::array<std::size_t, 360> bins{};
  for (const auto& p : cloud.points)
    if (p.x() != 0.0f || p.y() != 0.0f) {
      const double azimuth = std::atan2(double(p.y()), double(p.x())) * kRadToDeg;  // -180..180
      ++bins[std::min(359, int(azimuth + 180.0))];
    }
  // Stray returns (dust, reflections) should not close a gap: a bin needs a ten-thousandth of the points.
  const std::size_t needed = std::max<std::size_t>(1, cloud.size() / 10000);
  int widest = 0, widest_end = 0, run = 0;
  for (int i = 0; i < 720; ++i) {  // twice round, so a gap across the +-180 seam is counted whole
    run = bins[i % 360] < needed ? run + 1 : 0;
    if (run > widest) widest = std::min(run, 360), widest_end = i;
  }
  if (widest >= 360) return {0.0, 0.0};  // no points
  if (widest == 0) return {360.0, 0.0};  // all round: forward is as good a middle as any
  // The gap covers bins (widest_end - widest, widest_end]; the covered arc's middle is opposite the gap's middle.
  const double gap_middle = (widest_end + 1 - 0.5 * widest) - 180.0;
  return {360.0 - widest, std::fmod(gap_middle + 720.0, 360.0) - 180.0};
}

VirtualCamera chooseVirtualCamera(const PointCloud& cloud, const VirtualCameraOptions& options) {
  const AzimuthCoverage coverage = azimuthCoverage(cloud);
  const Eigen::Vector3d direction = options.direction.value_or(horizonDirection(coverage.centre_deg));
  if (coverage.coverage_deg > options.panorama_above_deg) return virtualEquirectangular(options.width, direction);
  return virtualPinhole(direction, options.horizontal_fov_deg, options.width, options.height);
}

}  // namespace raves
