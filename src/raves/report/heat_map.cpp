#include "raves/report/heat_map.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"

namespace raves {

ImageU8 contributionHeatMap(const ImageU8& image, const std::vector<Eigen::Vector2d>& pixels,
                            const std::vector<double>& contributions) {
  cv::Mat base;
  const cv::Mat src = asMat(image);
  if (src.channels() == 1) {
    cv::cvtColor(src, base, cv::COLOR_GRAY2BGR);
  } else {
    base = src.clone();
  }
  base *= 0.4;  // dim the photo so the features stand out
  if (!contributions.empty()) {
    std::vector<double> sorted = contributions;
    std::sort(sorted.begin(), sorted.end());
    const double lo = sorted[sorted.size() * 2 / 100], hi = sorted[sorted.size() * 98 / 100];
    const int radius = std::max(2, image.width / 400);
    // Low contributions first, so the informative features are drawn on top.
    std::vector<std::size_t> order(pixels.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return contributions[a] < contributions[b]; });
    for (std::size_t i : order) {
      const double t = hi > lo ? std::clamp((contributions[i] - lo) / (hi - lo), 0.0, 1.0) : 1.0;
      const cv::Scalar colour(0, 255, 255 * (1.0 - t));  // BGR: yellow (0,255,255) to green (0,255,0)
      cv::circle(base, cv::Point(int(pixels[i].x() + 0.5), int(pixels[i].y() + 0.5)), radius, colour, cv::FILLED,
                 cv::LINE_AA);
    }
  }
  return fromMat<std::uint8_t>(base);
}

}  // namespace raves
