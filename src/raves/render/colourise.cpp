#include "raves/render/colourise.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "raves/render/lidar_image.hpp"
#include "raves/render/projection.hpp"

namespace raves {
namespace {

// Channel c of the image at a sub-pixel position (pixel centres at integers), clamped at the border.
double bilinear(const ImageU8& image, float u, float v, int c) {
  const int x0 = std::clamp(int(std::floor(u)), 0, image.width - 1), y0 = std::clamp(int(std::floor(v)), 0, image.height - 1);
  const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
  const double a = std::clamp(u - x0, 0.0f, 1.0f), b = std::clamp(v - y0, 0.0f, 1.0f);
  return (1 - a) * (1 - b) * image.at(x0, y0, c) + a * (1 - b) * image.at(x1, y0, c) + (1 - a) * b * image.at(x0, y1, c) +
         a * b * image.at(x1, y1, c);
}

}  // namespace

PointColours colourisePoints(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                             const Eigen::Isometry3d& T_camera_lidar, const ColouriseOptions& options) {
  if (image.width != camera.width() || image.height != camera.height())
    throw std::invalid_argument("colourisePoints: the image is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " but the camera is " + std::to_string(camera.width()) +
                                "x" + std::to_string(camera.height()));
  LidarImageOptions render;
  render.normalisation = IntensityNormalisation::None;
  render.splat_radius = options.splat_radius;
  render.occlusion_margin = options.occlusion_margin;
  const LidarImage zbuffered = renderLidarImage(cloud, camera, T_camera_lidar, render);
  const ProjectedCloud projected = projectCloud(cloud, camera, T_camera_lidar, render.min_depth, render.max_depth);

  PointColours out;
  out.rgb.assign(cloud.size(), options.hidden_rgb);
  out.visible.assign(cloud.size(), 0);
  const bool grey = image.channels < 3;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cloud.size(), 8192), [&](const tbb::blocked_range<std::size_t>& block) {
    for (std::size_t i = block.begin(); i != block.end(); ++i) {
      if (!projected.visible(i)) continue;
      // Seen when the point survives the z-buffer at its own pixel (its splat may survive elsewhere).
      const Eigen::Vector2i px = projected.nearestPixel(i);
      const auto kept = zbuffered.pointsAt(px.x(), px.y());
      if (std::find(kept.begin(), kept.end(), std::uint32_t(i)) == kept.end()) continue;
      const float u = projected.pixel[i].x(), v = projected.pixel[i].y();
      for (int c = 0; c < 3; ++c)  // BGR to RGB
        out.rgb[i][c] = std::uint8_t(std::lround(bilinear(image, u, v, grey ? 0 : 2 - c)));
      out.visible[i] = 1;
    }
  });
  out.visible_count = std::size_t(std::count(out.visible.begin(), out.visible.end(), 1));
  return out;
}

}  // namespace raves
