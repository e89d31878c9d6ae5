#include "raves/eval/targetless_score.hpp"

#include <algorithm>
#include <cmath>

#include "raves/calib/intensity_information.hpp"
#include "raves/features/depth_edges.hpp"
#include "raves/features/image_edges.hpp"
#include "raves/features/ring_edges.hpp"
#include "raves/render/projection.hpp"

namespace raves {

namespace {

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

}  // namespace

struct TargetlessScorer::Data {
  const CameraModel& camera;
  PointCloud edges;
  ImageF proximity;
  double chance = 0.0;
  IntensityInformation information;
};

TargetlessScorer::TargetlessScorer(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera)
    : data_(new Data{camera, edgePoints(cloud), {}, 0.0, IntensityInformation(cloud, image, camera)}) {
  // A blur of ~1/640 of the image width: a few pixels, wide enough for the scatter of LiDAR edges.
  data_->proximity = proximityMap(image, std::max(1.5, image.width / 640.0), &data_->chance);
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

  s.mutual_information_bits = data_->information.bits(T_camera_lidar);
  return s;
}

}  // namespace raves
