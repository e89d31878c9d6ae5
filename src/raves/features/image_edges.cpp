#include "raves/features/image_edges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "raves/core/opencv_bridge.hpp"

namespace raves {
namespace {

// The q-quantile of |gradient| over all pixels, from a 1-unit histogram (the 3x3 Sobel L2 magnitude of an
// 8-bit image is below 1443).
double magnitudeQuantile(const cv::Mat& magnitude, double q) {
  constexpr int kBins = 1500;
  std::vector<std::uint64_t> histogram(kBins, 0);
  for (int y = 0; y < magnitude.rows; ++y) {
    const float* row = magnitude.ptr<float>(y);
    for (int x = 0; x < magnitude.cols; ++x) ++histogram[std::min(kBins - 1, int(row[x]))];
  }
  const double target = q * double(magnitude.total());
  std::uint64_t cumulative = 0;
  for (int b = 0; b < kBins; ++b) {
    cumulative += histogram[b];
    if (double(cumulative) >= target) return b + 0.5;
  }
  return kBins;
}

float bilinear(const cv::Mat& m, float x, float y) {
  x = std::clamp(x, 0.0f, float(m.cols - 1));
  y = std::clamp(y, 0.0f, float(m.rows - 1));
  const int x0 = std::max(0, std::min(int(x), m.cols - 2)), y0 = std::max(0, std::min(int(y), m.rows - 2));
  const int x1 = std::min(x0 + 1, m.cols - 1), y1 = std::min(y0 + 1, m.rows - 1);
  const float fx = x - x0, fy = y - y0;
  const float a = m.at<float>(y0, x0), b = m.at<float>(y0, x1), c = m.at<float>(y1, x0), d = m.at<float>(y1, x1);
  return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

}  // namespace

ImageEdges detectImageEdges(const ImageU8& image, const ImageEdgeOptions& options) {
  if (image.empty() || image.width <= 0 || image.height <= 0) throw std::invalid_argument("detectImageEdges: empty image");
  cv::Mat grey = greyMat(image);
  if (options.blur_sigma > 0.0) {
    cv::Mat blurred;
    cv::GaussianBlur(grey, blurred, cv::Size(0, 0), options.blur_sigma, options.blur_sigma, cv::BORDER_REPLICATE);
    grey = blurred;
  }
  cv::Mat dx, dy;
  cv::Sobel(grey, dx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(grey, dy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Mat fdx, fdy, magnitude;
  dx.convertTo(fdx, CV_32F);
  dy.convertTo(fdy, CV_32F);
  cv::magnitude(fdx, fdy, magnitude);

  ImageEdges out;
  out.width = image.width;
  out.height = image.height;
  double high = options.high_threshold, low = options.low_threshold;
  if (high <= 0.0) {
    const double median = magnitudeQuantile(magnitude, 0.5);
    const double percentile = magnitudeQuantile(magnitude, std::clamp(options.auto_high_percentile, 0.0, 1.0));
    high = std::max({percentile, options.auto_high_median_factor * median, options.auto_high_floor});
  }
  if (low <= 0.0) low = options.auto_low_ratio * high;
  low = std::min(low, high);
  out.high_threshold = high;
  out.low_threshold = low;

  cv::Mat canny;
  cv::Canny(dx, dy, canny, low, high, /*L2gradient=*/true);

  if (options.min_chain_pixels > 1) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(canny, labels, stats, centroids, 8, CV_32S);
    std::vector<std::uint8_t> keep(n, 0);
    for (int i = 1; i < n; ++i) keep[i] = stats.at<int>(i, cv::CC_STAT_AREA) >= options.min_chain_pixels;
    for (int y = 0; y < canny.rows; ++y) {
      std::uint8_t* row = canny.ptr<std::uint8_t>(y);
      const int* lab = labels.ptr<int>(y);
      for (int x = 0; x < canny.cols; ++x)
        if (row[x] && !keep[lab[x]]) row[x] = 0;
    }
  }

  for (int y = 0; y < canny.rows; ++y) {
    const std::uint8_t* row = canny.ptr<std::uint8_t>(y);
    for (int x = 0; x < canny.cols; ++x) {
      if (!row[x]) continue;
      const float gx = fdx.at<float>(y, x), gy = fdy.at<float>(y, x);
      const float m0 = magnitude.at<float>(y, x);
      if (m0 <= 0.0f) continue;
      EdgePixel e;
      e.x = x;
      e.y = y;
      e.normal = Eigen::Vector2f(gx / m0, gy / m0);
      e.strength = m0;
      e.position = Eigen::Vector2f(float(x), float(y));
      if (options.subpixel) {
        // Parabola through the magnitude at -1, 0, +1 px along the normal: its peak is the edge.
        const float mm = bilinear(magnitude, x - e.normal.x(), y - e.normal.y());
        const float mp = bilinear(magnitude, x + e.normal.x(), y + e.normal.y());
        const float denom = mm - 2.0f * m0 + mp;
        if (denom < 0.0f) {
          const float offset = std::clamp(0.5f * (mm - mp) / denom, -0.5f, 0.5f);
          e.position += offset * e.normal;
        }
      }
      out.pixels.push_back(e);
    }
  }
  return out;
}

ImageU8 edgeMask(const ImageEdges& edges) {
  ImageU8 mask(edges.width, edges.height, 1, 0);
  for (const auto& e : edges.pixels) mask.at(e.x, e.y) = 255;
  return mask;
}

EdgeDistanceMap edgeDistanceTransform(const ImageEdges& edges) {
  EdgeDistanceMap out;
  out.distance = ImageF(edges.width, edges.height, 1, std::numeric_limits<float>::infinity());
  out.nearest.assign(std::size_t(edges.width) * edges.height, -1);
  if (edges.pixels.empty() || edges.width <= 0 || edges.height <= 0) return out;
  // distanceTransform measures to zero pixels: edges are 0, the rest 255.
  cv::Mat src(edges.height, edges.width, CV_8U, cv::Scalar(255));
  for (const auto& e : edges.pixels) src.at<std::uint8_t>(e.y, e.x) = 0;
  cv::Mat dist, labels;
  cv::distanceTransform(src, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  // Each zero pixel gets its own label; read them back at the edge pixels to map labels to edge indices.
  double maxLabel = 0;
  cv::minMaxLoc(labels, nullptr, &maxLabel);
  std::vector<std::int32_t> labelToEdge(std::size_t(maxLabel) + 1, -1);
  for (std::size_t i = 0; i < edges.pixels.size(); ++i) {
    const int label = labels.at<int>(edges.pixels[i].y, edges.pixels[i].x);
    if (label >= 0 && std::size_t(label) < labelToEdge.size()) labelToEdge[label] = std::int32_t(i);
  }
  cv::Mat view = asMat(out.distance);
  dist.copyTo(view);
  for (int y = 0; y < edges.height; ++y) {
    const int* lab = labels.ptr<int>(y);
    for (int x = 0; x < edges.width; ++x) {
      const int label = lab[x];
      out.nearest[std::size_t(y) * edges.width + x] =
          (label >= 0 && std::size_t(label) < labelToEdge.size()) ? labelToEdge[label] : -1;
    }
  }
  return out;
}

}  // namespace raves
