#include "raves/features/intensity_edges.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "raves/core/transform.hpp"
#include "raves/features/direction_cone.hpp"
#include "raves/features/image_edges.hpp"
#include "raves/render/lidar_image.hpp"
#include "raves/render/virtual_camera.hpp"

namespace raves {

namespace {

// Where the cloud lies as seen from the origin, and the mean angular spacing between neighbouring points (from the
// solid angle its directions cover in 1-degree cells).
struct AngularExtent {
  DirectionCone cone;  // the 97th percentile of the angles from the mean direction, over every 16th point
  double spacing_deg = 0.0;
};

AngularExtent angularExtent(const PointCloud& cloud) {
  AngularExtent e;
  e.cone = directionCone(cloud, 0.97, 16);
  if (e.cone.points == 0) return e;
  std::vector<char> covered(360 * 180, 0);
  for (const auto& p : cloud.points) {
    const double r = p.norm();
    if (!(r > 0)) continue;
    const Eigen::Vector3d u = p.cast<double>() / r;
    const int az = std::clamp(int((std::atan2(u.y(), u.x()) + std::numbers::pi) / kDegToRad), 0, 359);
    const int el = std::clamp(int((std::asin(std::clamp(u.z(), -1.0, 1.0)) + std::numbers::pi / 2) / kDegToRad), 0, 179);
    covered[el * 360 + az] = 1;
  }
  double solid_deg2 = 0.0;
  for (int el = 0; el < 180; ++el)
    for (int az = 0; az < 360; ++az)
      if (covered[el * 360 + az]) solid_deg2 += std::cos((el + 0.5 - 90.0) * kDegToRad);
  e.spacing_deg = std::sqrt(solid_deg2 / double(e.cone.points));
  return e;
}

// A view holding the whole cloud at about the requested pixel size: a pinhole for a cone narrower than
// 150 degrees, a panorama otherwise.
VirtualCamera viewFor(const AngularExtent& extent, double pixel_deg, int max_width) {
  const double fov_deg = 2.0 * extent.cone.half_angle_rad / kDegToRad + 4.0;
  if (fov_deg < 150.0) {
    const double half = 0.5 * fov_deg * kDegToRad;
    const int width = std::clamp(int(2.0 * std::tan(half) / (pixel_deg * kDegToRad)), 64, max_width);
    return virtualPinhole(extent.cone.axis, fov_deg, width, width);
  }
  return virtualEquirectangular(std::clamp(int(360.0 / pixel_deg), 128, 2 * max_width), extent.cone.axis);
}

// Depth of pixel (x, y) when its 5x5 neighbourhood is fully rendered and continuous, else 0: its depths spread
// over at most `max_spread` of the pixel's, with no jump between neighbouring ones (sorted) of more than
// `max_gap`. An occlusion boundary leaves one large jump; range noise and registration error spread a surface's
// depths without one.
float continuousDepth(const ImageF& depth, int x, int y, double max_spread, double max_gap) {
  std::array<float, 25> depths;
  std::size_t n = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      if (!depth.contains(x + dx, y + dy)) return 0.f;
      const float d = depth.at(x + dx, y + dy);
      if (!(d > 0.f)) return 0.f;
      depths[n++] = d;
    }
  std::sort(depths.begin(), depths.end());
  float largest_gap = 0.f;
  for (std::size_t i = 1; i < n; ++i) largest_gap = std::max(largest_gap, depths[i] - depths[i - 1]);
  const float centre = depth.at(x, y);
  const bool continuous = depths[n - 1] - depths[0] <= max_spread * centre && largest_gap <= max_gap * centre;
  return continuous ? centre : 0.f;
}

}  // namespace

IntensityEdgeOptions IntensityEdgeOptions::spinningMap() {
  IntensityEdgeOptions options;
  options.blur_sigma_px = 2.0;
  options.max_depth_spread = std::numeric_limits<double>::infinity();
  return options;
}

std::vector<EdgePoint3D> extractIntensityEdges(const PointCloud& cloud, const IntensityEdgeOptions& options) {
  if (!cloud.hasIntensity() || cloud.size() < 100) return {};
  const AngularExtent extent = angularExtent(cloud);
  const double pixel_deg =
      std::clamp(options.pixel_per_spacing * extent.spacing_deg, options.min_pixel_deg, options.max_pixel_deg);
  const VirtualCamera view = viewFor(extent, pixel_deg, options.max_width);

  LidarImageOptions render;
  render.fill_holes_radius = 2;
  const LidarImage lidar = renderLidarImage(cloud, *view.camera, view.T_camera_lidar, render);
  ImageU8 grey(lidar.intensity.width, lidar.intensity.height);
  for (std::size_t i = 0; i < grey.data.size(); ++i)
    grey.data[i] = std::uint8_t(std::lround(255.f * std::clamp(lidar.intensity.data[i], 0.f, 1.f)));
  ImageEdgeOptions detect;
  detect.min_chain_pixels = 8;
  detect.blur_sigma = options.blur_sigma_px;
  const ImageEdges edges = detectImageEdges(grey, detect);

  const Eigen::Isometry3d T_lidar_view = view.T_camera_lidar.inverse();
  std::vector<EdgePoint3D> out;
  for (const auto& e : edges.pixels) {
    const float depth = continuousDepth(lidar.depth, e.x, e.y, options.max_depth_spread, options.max_depth_gap);
    if (depth <= 0.f) continue;
    const Eigen::Vector2d at = e.position.cast<double>();
    const Eigen::Vector2d tangent(-e.normal.y(), e.normal.x());
    const auto ray = view.camera->unproject(at), ray_along = view.camera->unproject(at + tangent);
    if (!ray || !ray_along) continue;
    EdgePoint3D p;
    p.point = (T_lidar_view * (depth * ray->normalized())).cast<float>();
    const Eigen::Vector3d along = T_lidar_view * (depth * ray_along->normalized());
    p.direction = (along.cast<float>() - p.point).normalized();
    p.kind = EdgeKind::IntensityChange;
    out.push_back(p);
  }
  if (out.size() > options.max_points) {
    std::vector<EdgePoint3D> kept;
    const double stride = double(out.size()) / double(options.max_points);
    for (std::size_t k = 0; k < options.max_points; ++k) kept.push_back(out[std::size_t(k * stride)]);
    out.swap(kept);
  }
  return out;
}

}  // namespace raves
