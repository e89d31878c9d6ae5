#include "raves/matching/matching_views.hpp"

#include <algorithm>
#include <cmath>

#include "raves/core/transform.hpp"

namespace raves {
namespace {

constexpr double kMaxHalfAngleDeg = 60.0;

double elevationExtentDeg(const PointCloud& cloud) {
  std::vector<float> elevations;
  elevations.reserve(cloud.size());
  for (const auto& p : cloud.points) {
    const float horizontal = std::hypot(p.x(), p.y());
    if (horizontal > 0 || p.z() != 0) elevations.push_back(std::abs(std::atan2(p.z(), horizontal)) * float(kRadToDeg));
  }
  if (elevations.empty()) return 0.0;
  const auto p99 = elevations.begin() + std::ptrdiff_t((elevations.size() - 1) * 0.99);
  std::nth_element(elevations.begin(), p99, elevations.end());
  return std::min(kMaxHalfAngleDeg, double(*p99) + 2.0);
}

}  // namespace

double pixelAngleRad(const CameraModel& camera) {
  const Eigen::Vector2d centre(camera.width() / 2.0, camera.height() / 2.0);
  const auto a = camera.unproject(centre), b = camera.unproject(centre + Eigen::Vector2d(1.0, 0.0));
  if (!a || !b) return 1e-3;
  return std::atan2(a->cross(*b).norm(), a->dot(*b));
}

std::vector<VirtualCamera> matchingViews(const PointCloud& cloud, const CameraModel& camera,
                                         const MatchingViewOptions& options) {
  if (cloud.empty()) return {};
  const AzimuthCoverage coverage = azimuthCoverage(cloud);
  const bool panorama = coverage.coverage_deg > options.panorama_above_deg;
  const double half_width_deg =
      panorama ? options.panorama_view_fov_deg / 2.0 : std::min(kMaxHalfAngleDeg, coverage.coverage_deg / 2.0 + 3.0);
  const double half_height_deg = std::max(5.0, elevationExtentDeg(cloud));
  const double tan_w = std::tan(half_width_deg * kDegToRad), tan_h = std::tan(half_height_deg * kDegToRad);
  double focal = 1.0 / pixelAngleRad(camera);
  focal = std::min({focal, options.max_view_size / (2.0 * tan_w), options.max_view_size / (2.0 * tan_h)});
  const int width = std::max(16, int(std::lround(2.0 * focal * tan_w)));
  const int height = std::max(16, int(std::lround(2.0 * focal * tan_h)));
  if (panorama) return horizonViews(options.panorama_views, width, height, options.panorama_view_fov_deg);
  const double azimuth = coverage.centre_deg * kDegToRad;
  std::vector<VirtualCamera> views;
  views.push_back(virtualPinhole({std::cos(azimuth), std::sin(azimuth), 0.0}, 2.0 * half_width_deg, width, height));
  return views;
}

}  // namespace raves
