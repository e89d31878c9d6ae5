#include "raves/eval/targetless_score.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"
#include "raves/features/depth_edges.hpp"
#include "raves/features/image_edges.hpp"
#include "raves/features/ring_edges.hpp"
#include "raves/render/projection.hpp"

namespace raves {

namespace {

constexpr int kBins = 32;  // per axis of the joint histogram: enough levels, few empty cells at ~10^4 points

PointCloud edgePoints(const PointCloud& cloud) {
  PointCloud edges;
  for (const auto& e : extractDepthEdges(cloud)) edges.points.push_back(e.point);
  for (const auto& e : extractRingEdges(cloud).edges) edges.points.push_back(e.point);
  return edges;
}

// exp(-d^2 / 2 sigma^2) of the distance to the nearest image edge, and its mean over the image (chance).
ImageF proximityMap(const ImageU8& image, double sigma_px, double* chance) {
  const EdgeDistanceMap distances = edgeDistanceTransform(detectImageEdges(image));
  ImageF map(image.width, image.height, 1, 0.0f);
  double sum = 0.0;
  for (std::size_t i = 0; i < map.data.size(); ++i) {
    const double d = distances.distance.data[i];
    map.data[i] = std::isfinite(d) ? float(std::exp(-0.5 * d * d / (sigma_px * sigma_px))) : 0.0f;
    sum += map.data[i];
  }
  *chance = sum / double(map.data.size());
  return map;
}

ImageU8 greyOf(const ImageU8& image) {
  if (image.channels == 1) return image;
  cv::Mat grey;
  cv::cvtColor(asMat(image), grey, image.channels == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return fromMat<std::uint8_t>(grey);
}

// Intensity bins from the cloud's own 1st-99th percentile range, so one outlier does not empty the bins.
std::vector<int> intensityBins(const PointCloud& cloud) {
  std::vector<float> sorted = cloud.intensity;
  std::sort(sorted.begin(), sorted.end());
  const float lo = sorted[sorted.size() / 100], hi = sorted[sorted.size() * 99 / 100];
  std::vector<int> bins(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    bins[i] = std::clamp(int((cloud.intensity[i] - lo) / std::max(hi - lo, 1e-6f) * kBins), 0, kBins - 1);
  return bins;
}

double mutualInformationBits(const std::vector<std::array<int, 2>>& pairs) {
  std::vector<double> joint(kBins * kBins, 0.0), a(kBins, 0.0), b(kBins, 0.0);
  for (const auto& p : pairs) joint[p[0] * kBins + p[1]] += 1.0;
  const double n = double(pairs.size());
  for (int i = 0; i < kBins; ++i)
    for (int j = 0; j < kBins; ++j) {
      a[i] += joint[i * kBins + j] / n;
      b[j] += joint[i * kBins + j] / n;
    }
  double mi = 0.0;
  for (int i = 0; i < kBins; ++i)
    for (int j = 0; j < kBins; ++j) {
      const double p = joint[i * kBins + j] / n;
      if (p > 0) mi += p * std::log2(p / (a[i] * b[j]));
    }
  return mi;
}

}  // namespace

struct TargetlessScorer::Data {
  const PointCloud& cloud;
  const CameraModel& camera;
  PointCloud edges;
  ImageF proximity;
  double chance = 0.0;
  ImageU8 grey;
  std::vector<int> intensity_bins;
};

TargetlessScorer::TargetlessScorer(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera)
    : data_(new Data{cloud, camera, edgePoints(cloud), {}, 0.0, greyOf(image), {}}) {
  // A blur of ~1/640 of the image width: a few pixels, wide enough for the scatter of LiDAR edges.
  data_->proximity = proximityMap(image, std::max(1.5, image.width / 640.0), &data_->chance);
  if (cloud.hasIntensity() && cloud.size() > 100) data_->intensity_bins = intensityBins(cloud);
}

TargetlessScorer::~TargetlessScorer() = default;

TargetlessScore TargetlessScorer::score(const Eigen::Isometry3d& T_camera_lidar) const {
  TargetlessScore s;
  const ProjectedCloud edges = projectCloud(data_->edges, data_->camera, T_camera_lidar);
  double sum = 0.0;
  for (std::size_t i = 0; i < data_->edges.size(); ++i) {
    if (!edges.visible(i)) continue;
    const Eigen::Vector2i px = edges.nearestPixel(i);
    if (!data_->proximity.contains(px.x(), px.y())) continue;
    sum += data_->proximity.at(px.x(), px.y());
    ++s.edge_points_visible;
  }
  if (s.edge_points_visible > 0) s.edge_alignment = sum / double(s.edge_points_visible) - data_->chance;

  if (!data_->intensity_bins.empty()) {
    const ProjectedCloud points = projectCloud(data_->cloud, data_->camera, T_camera_lidar);
    std::vector<std::array<int, 2>> pairs;
    for (std::size_t i = 0; i < data_->cloud.size(); ++i) {
      if (!points.visible(i)) continue;
      const Eigen::Vector2i px = points.nearestPixel(i);
      if (!data_->grey.contains(px.x(), px.y())) continue;
      pairs.push_back({data_->intensity_bins[i], data_->grey.at(px.x(), px.y()) * kBins / 256});
    }
    s.intensity_points_visible = pairs.size();
    if (pairs.size() >= 100) s.mutual_information_bits = mutualInformationBits(pairs);
  }
  return s;
}

}  // namespace raves
