#include "raves/mapping/range_image.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "raves/core/transform.hpp"

namespace raves::mapping {
namespace {

double elevationOf(const Eigen::Vector3f& p) { return std::atan2(double(p.z()), std::hypot(double(p.x()), double(p.y()))); }

}  // namespace

RangeImage::RangeImage(const std::vector<Eigen::Vector3f>& points, const RangeImageResolution& resolution)
    : azimuth_step_(resolution.azimuth_deg * kDegToRad), elevation_step_(resolution.elevation_deg * kDegToRad) {
  columns_ = int(std::ceil(2 * std::numbers::pi / azimuth_step_));
  // Rows only over the elevations the scan covers, so a narrow-beam LiDAR costs a narrow image.
  int low = 0, high = -1;
  for (const Eigen::Vector3f& p : points) {
    if (p.squaredNorm() == 0) continue;
    const int row = int(std::floor(elevationOf(p) / elevation_step_));
    if (high < low) low = high = row;
    low = std::min(low, row), high = std::max(high, row);
  }
  first_row_ = low;
  rows_ = high - low + 1;
  nearest_.assign(std::size_t(columns_) * std::size_t(std::max(rows_, 0)), 0.0f);
  for (const Eigen::Vector3f& p : points) {
    const int cell = cellOf(p);
    if (cell < 0) continue;
    float& r = nearest_[std::size_t(cell)];
    const float range = p.norm();
    if (r == 0 || range < r) r = range;
  }
}

int RangeImage::cellOf(const Eigen::Vector3f& p) const {
  if (rows_ <= 0 || p.squaredNorm() == 0) return -1;
  const int row = int(std::floor(elevationOf(p) / elevation_step_)) - first_row_;
  if (row < 0 || row >= rows_) return -1;
  const double azimuth = std::atan2(double(p.y()), double(p.x())) + std::numbers::pi;  // [0, 2 pi]
  const int column = std::min(columns_ - 1, int(azimuth / azimuth_step_));
  return row * columns_ + column;
}

float RangeImage::nearestRange(const Eigen::Vector3f& p) const {
  const int cell = cellOf(p);
  return cell < 0 ? 0.0f : nearest_[std::size_t(cell)];
}

}  // namespace raves::mapping
