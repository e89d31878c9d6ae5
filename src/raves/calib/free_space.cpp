#include "raves/calib/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "raves/core/transform.hpp"
#include "raves/features/direction_cone.hpp"

namespace raves {

namespace {

constexpr std::size_t kMinPoints = 1000;
constexpr std::size_t kConeSample = 50000;
// Directions beyond this quantile of the angle from the mean are strays, not the field of view's edge.
constexpr double kConeQuantile = 0.995;

// The cells of a square grid (side x side) inside the convex hull of the scanned ones: Return or Free.
std::vector<FreeSpace::Ray> withinHull(const std::vector<char>& scanned, int side) {
  std::vector<cv::Point2f> centres, hull;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      if (scanned[std::size_t(y) * side + x]) centres.emplace_back(float(x), float(y));
  if (centres.size() < 3) return {};
  cv::convexHull(centres, hull);
  std::vector<FreeSpace::Ray> rays(scanned.size(), FreeSpace::Ray::Outside);
  for (int y = 0; y < side; ++y) {
    // A row meets a convex polygon in one interval.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < hull.size(); ++k) {
      const cv::Point2f a = hull[k], b = hull[(k + 1) % hull.size()];
      if ((a.y - y) * (b.y - y) > 0) continue;  // the edge does not reach this row
      if (a.y == b.y) {
        lo = std::min({lo, double(a.x), double(b.x)}), hi = std::max({hi, double(a.x), double(b.x)});
        continue;
      }
      const double x = a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y);
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
    if (lo > hi) continue;
    for (int x = int(std::ceil(lo)); x <= int(std::floor(hi)) && x < side; ++x) {
      const std::size_t cell = std::size_t(y) * side + x;
      rays[cell] = scanned[cell] ? FreeSpace::Ray::Return : FreeSpace::Ray::Free;
    }
  }
  return rays;
}

// A free cell beside a scanned one is taken for a gap in the scan pattern (between the rings of a cropped spinning
// sweep, or where the points fall sparse), not for free space.
void dropFreeBesideScanned(const std::vector<char>& scanned, int side, std::vector<FreeSpace::Ray>& rays) {
  const std::vector<FreeSpace::Ray> before = rays;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const std::size_t cell = std::size_t(y) * side + x;
      if (before[cell] != FreeSpace::Ray::Free) continue;
      for (int ny = std::max(0, y - 1); ny <= std::min(side - 1, y + 1); ++ny)
        for (int nx = std::max(0, x - 1); nx <= std::min(side - 1, x + 1); ++nx)
          if (scanned[std::size_t(ny) * side + nx]) rays[cell] = FreeSpace::Ray::Outside;
    }
}

}  // namespace

FreeSpace::FreeSpace(const PointCloud& cloud, double max_half_angle_deg) {
  const DirectionCone cone = directionCone(cloud, kConeQuantile, cloud.size() / kConeSample);
  if (cone.points < kMinPoints || cone.half_angle_rad >= max_half_angle_deg * kDegToRad) return;
  half_angle_deg_ = cone.half_angle_rad / kDegToRad;
  cos_half_angle_ = std::cos(cone.half_angle_rad);
  // Cells three times the points' mean spacing over the cone, so that a cell the LiDAR scanned holds points.
  const double solid_angle = 2.0 * std::numbers::pi * (1.0 - cos_half_angle_);
  cell_deg_ = std::clamp(3.0 * std::sqrt(solid_angle / double(cone.points)) / kDegToRad, 0.2, 3.0);
  cell_tangent_ = std::tan(cell_deg_ * kDegToRad);
  extent_tangent_ = std::tan(cone.half_angle_rad);
  cells_per_side_ = int(std::ceil(2.0 * extent_tangent_ / cell_tangent_));
  const Eigen::Vector3d x_axis = cone.axis.unitOrthogonal();
  R_view_lidar_.row(0) = x_axis.transpose();
  R_view_lidar_.row(1) = cone.axis.cross(x_axis).transpose();
  R_view_lidar_.row(2) = cone.axis.transpose();

  std::vector<char> scanned(std::size_t(cells_per_side_) * cells_per_side_, 0);
  for (const auto& p : cloud.points)
    if (const int cell = cellOf(p.cast<double>()); cell >= 0) scanned[std::size_t(cell)] = 1;
  // The field of view is the convex hull of the scanned cells: where no point bounds it (sky at its edge), no ray
  // counts as free, so that the edge is never guessed.
  rays_ = withinHull(scanned, cells_per_side_);
  if (!rays_.empty()) dropFreeBesideScanned(scanned, cells_per_side_, rays_);
}

int FreeSpace::cellOf(const Eigen::Vector3d& direction) const {
  const Eigen::Vector3d v = R_view_lidar_ * direction;
  if (!(v.z() > cos_half_angle_ * v.norm())) return -1;
  const int x = int(std::floor((v.x() / v.z() + extent_tangent_) / cell_tangent_));
  const int y = int(std::floor((v.y() / v.z() + extent_tangent_) / cell_tangent_));
  if (x < 0 || y < 0 || x >= cells_per_side_ || y >= cells_per_side_) return -1;
  return y * cells_per_side_ + x;
}

FreeSpace::Ray FreeSpace::along(const Eigen::Vector3d& direction) const {
  if (!usable()) return Ray::Outside;
  const int cell = cellOf(direction);
  return cell < 0 ? Ray::Outside : rays_[std::size_t(cell)];
}

}  // namespace raves
