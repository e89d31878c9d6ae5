#include "raves/calib/intensity_information.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "raves/core/opencv_bridge.hpp"
#include "raves/render/projection.hpp"

namespace raves {

namespace {

constexpr int kBins = IntensityInformation::kBins;
constexpr int kNothing = kBins;  // the intensity class of a ray with no return
constexpr double kGridPixels = 65536.0;
// Fewer pixels in view with returns give the rays with none no weight: the density would be a guess.
constexpr double kMinReturnPixels = 256.0;

// Equal-population bins of 256 grey levels: the scores do not depend on exposure or contrast.
std::array<std::uint8_t, 256> equalisedLevels(const std::array<double, 256>& histogram) {
  double total = 0.0;
  for (const double h : histogram) total += h;
  std::array<std::uint8_t, 256> bin_of{};
  double below = 0.0;
  for (int level = 0; level < 256; ++level) {
    // The bin of a level's middle rank, so a level holding many pixels is not split.
    const double middle = (below + 0.5 * histogram[level]) / std::max(total, 1.0);
    bin_of[level] = std::uint8_t(std::min(kBins - 1, int(middle * kBins)));
    below += histogram[level];
  }
  return bin_of;
}

ImageU8 greyBins(const ImageU8& image) {
  const cv::Mat grey = greyMat(image);
  std::array<double, 256> histogram{};
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) histogram[grey.at<std::uint8_t>(y, x)] += 1.0;
  const auto bin_of = equalisedLevels(histogram);
  ImageU8 bins(grey.cols, grey.rows, 1, 0);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) bins.at(x, y) = bin_of[grey.at<std::uint8_t>(y, x)];
  return bins;
}

// Equal-population bins of the points' intensities (ranks), whatever their scale: 0..1, 0..255, 16 bit.
std::vector<std::uint8_t> intensityBins(const std::vector<float>& intensity) {
  std::vector<std::size_t> order(intensity.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return intensity[a] < intensity[b]; });
  std::vector<std::uint8_t> bins(intensity.size());
  // Equal values share the bin of their middle rank.
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first;
    while (last + 1 < order.size() && intensity[order[last + 1]] == intensity[order[first]]) ++last;
    const double middle = 0.5 * double(first + last + 1) / double(order.size());
    const auto bin = std::uint8_t(std::min(kBins - 1, int(middle * kBins)));
    for (std::size_t k = first; k <= last; ++k) bins[order[k]] = bin;
    first = last + 1;
  }
  return bins;
}

}  // namespace

IntensityInformation::IntensityInformation(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                                           std::size_t max_points)
    : camera_(camera) {
  if (!cloud.hasIntensity() || cloud.size() < kMinVisiblePoints) return;
  const std::size_t n = cloud.size(), kept = std::min(n, max_points);
  std::vector<float> intensity;
  for (std::size_t k = 0; k < kept; ++k) {
    points_.points.push_back(cloud.points[k * n / kept]);
    intensity.push_back(cloud.intensity[k * n / kept]);
  }
  const auto [lo, hi] = std::minmax_element(intensity.begin(), intensity.end());
  if (*lo == *hi) {
    points_.points.clear();
    return;
  }
  intensity_bins_ = intensityBins(intensity);
  grey_bins_ = greyBins(image);
  free_space_ = FreeSpace(cloud);
  if (!free_space_.usable()) return;
  const int step = std::max(1, int(std::ceil(std::sqrt(double(image.width) * image.height / kGridPixels))));
  for (int y = step / 2; y < image.height; y += step)
    for (int x = step / 2; x < image.width; x += step)
      if (const auto bearing = camera.unproject(Eigen::Vector2d(x, y))) {
        grid_bearings_.push_back(*bearing);
        grid_grey_bins_.push_back(grey_bins_.at(x, y));
      }
}

std::optional<double> IntensityInformation::bits(const Eigen::Isometry3d& T_camera_lidar) const {
  if (!usable()) return std::nullopt;
  const ProjectedCloud projected = projectCloud(points_, camera_, T_camera_lidar);
  std::vector<double> joint((kBins + 1) * kBins, 0.0), a(kBins + 1, 0.0), b(kBins, 0.0);
  double n = 0.0;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!projected.visible(i)) continue;
    const Eigen::Vector2i px = projected.nearestPixel(i);
    if (!grey_bins_.contains(px.x(), px.y())) continue;
    const int x = intensity_bins_[i], y = grey_bins_.at(px.x(), px.y());
    joint[x * kBins + y] += 1.0;
    a[x] += 1.0;
    b[y] += 1.0;
    n += 1.0;
  }
  if (n < double(kMinVisiblePoints)) return std::nullopt;
  addRaysWithoutReturn(T_camera_lidar, n, joint, a, b);
  n = 0.0;
  for (const double count : a) n += count;
  double nats = 0.0;
  int occupied_joint = 0, occupied_a = 0, occupied_b = 0;
  for (int y = 0; y < kBins; ++y) occupied_b += b[y] > 0;
  for (int x = 0; x <= kNothing; ++x) {
    occupied_a += a[x] > 0;
    for (int y = 0; y < kBins; ++y) {
      const double c = joint[x * kBins + y];
      if (c == 0) continue;
      ++occupied_joint;
      nats += c / n * std::log(c * n / (a[x] * b[y]));
    }
  }
  // Miller-Madow: each entropy estimate is low by (occupied cells - 1) / 2n.
  nats -= double((occupied_joint - 1) - (occupied_a - 1) - (occupied_b - 1)) / (2.0 * n);
  return nats / std::log(2.0);
}

void IntensityInformation::addRaysWithoutReturn(const Eigen::Isometry3d& T_camera_lidar, double points_in_view,
                                                std::vector<double>& joint, std::vector<double>& a,
                                                std::vector<double>& b) const {
  if (grid_bearings_.empty()) return;
  const Eigen::Matrix3d R_lidar_camera = T_camera_lidar.linear().transpose();
  double with_return = 0.0;
  std::array<double, kBins> without_return{};
  for (std::size_t i = 0; i < grid_bearings_.size(); ++i) {
    const FreeSpace::Ray ray = free_space_.along(R_lidar_camera * grid_bearings_[i]);
    if (ray == FreeSpace::Ray::Return) with_return += 1.0;
    if (ray == FreeSpace::Ray::Free) without_return[grid_grey_bins_[i]] += 1.0;
  }
  if (with_return < kMinReturnPixels) return;
  // A grid pixel with a return stands for this many points in view.
  const double weight = points_in_view / with_return;
  for (int y = 0; y < kBins; ++y) {
    const double mass = weight * without_return[y];
    joint[kNothing * kBins + y] += mass;
    a[kNothing] += mass;
    b[y] += mass;
  }
}

}  // namespace raves
