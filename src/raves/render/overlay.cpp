#include "raves/render/overlay.hpp"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <bit>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "raves/core/opencv_bridge.hpp"
#include "raves/render/projection.hpp"

namespace raves {
namespace {

// Value at fraction `q` of the sorted values (interpolated between neighbours), without sorting them all.
float percentile(std::vector<float> values, double q) {
  const double position = q * double(values.size() - 1);
  const auto k = std::size_t(position);
  std::nth_element(values.begin(), values.begin() + k, values.end());
  if (k + 1 >= values.size()) return values[k];
  const float next = *std::min_element(values.begin() + k + 1, values.end());
  return float(values[k] + (position - double(k)) * (next - values[k]));
}

std::array<cv::Vec3b, 256> turboLut() {
  cv::Mat ramp(256, 1, CV_8U), colours;
  for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(i) = std::uint8_t(i);
  cv::applyColorMap(ramp, colours, cv::COLORMAP_TURBO);
  std::array<cv::Vec3b, 256> lut;
  for (int i = 0; i < 256; ++i) lut[i] = colours.at<cv::Vec3b>(i);
  return lut;
}

}  // namespace

ImageU8 drawOverlay(const ImageU8& image, const PointCloud& cloud, const CameraModel& camera,
                    const Eigen::Isometry3d& T_camera_lidar, const OverlayOptions& options) {
  if (image.width != camera.width() || image.height != camera.height())
    throw std::invalid_argument("drawOverlay: the image is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " but the camera is " + std::to_string(camera.width()) +
                                "x" + std::to_string(camera.height()));
  ImageU8 out(image.width, image.height, 3);
  cv::Mat canvas = asMat(out);
  if (image.channels == 1) cv::cvtColor(asMat(image), canvas, cv::COLOR_GRAY2BGR);
  else if (image.channels == 4) cv::cvtColor(asMat(image), canvas, cv::COLOR_BGRA2BGR);
  else asMat(image).copyTo(canvas);

  const ProjectedCloud projected = projectCloud(cloud, camera, T_camera_lidar, options.min_depth, options.max_depth);
  const bool by_intensity = options.colour == OverlayColour::Intensity && cloud.hasIntensity();
  // Inverse depth spreads the colours over the near range, where the points are dense and errors visible.
  std::vector<float> value(cloud.size(), 0.0f), visible_values;
  // Sort key: range bits (positive floats order like integers) above the index, so far-to-near is one sort.
  std::vector<std::uint64_t> order;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!projected.visible(i)) continue;
    value[i] = by_intensity ? cloud.intensity[i] : 1.0f / projected.range[i];
    visible_values.push_back(value[i]);
    order.push_back(std::uint64_t(std::bit_cast<std::uint32_t>(projected.range[i])) << 32 | i);
  }
  if (order.empty()) return out;
  tbb::parallel_sort(order.begin(), order.end(), std::greater<>());
  const float lo = percentile(visible_values, 0.02), hi = percentile(visible_values, 0.98);
  const float span = hi > lo ? hi - lo : 1.0f;

  static const std::array<cv::Vec3b, 256> lut = turboLut();
  std::vector<Eigen::Vector2i> disc;
  const int r = std::max(0, options.dot_radius);
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= r * r) disc.emplace_back(dx, dy);
  for (const std::uint64_t key : order) {
    const std::size_t i = key & 0xffffffffu;
    const int level = int(std::clamp((value[i] - lo) / span, 0.0f, 1.0f) * 255.0f + 0.5f);
    const Eigen::Vector2i c = projected.nearestPixel(i);
    for (const auto& d : disc) {
      const int x = c.x() + d.x(), y = c.y() + d.y();
      if (out.contains(x, y)) canvas.at<cv::Vec3b>(y, x) = lut[level];
    }
  }
  return out;
}

}  // namespace raves
