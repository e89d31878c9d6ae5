#pragma once
// Image edge pixels: Canny with automatic thresholds, sub-pixel positions along the gradient, unit gradient
// normals from Sobel, and a distance transform to the nearest edge for scoring.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "raves/core/image.hpp"

namespace raves {

/// Pixel coordinates follow OpenCV: the centre of pixel (x, y) is at (x, y).
struct EdgePixel {
  Eigen::Vector2f position = Eigen::Vector2f::Zero();  ///< sub-pixel when refined, else the pixel centre
  Eigen::Vector2f normal = Eigen::Vector2f::Zero();    ///< unit gradient direction (dark to bright)
  float strength = 0.0f;                               ///< gradient magnitude (3x3 Sobel, L2) at the pixel
  std::int32_t x = 0, y = 0;                           ///< the integer pixel
};

struct ImageEdgeOptions {
  /// Gaussian pre-blur sigma in px (0: none). 1 px suppresses sensor noise and JPEG blocking without moving
  /// step edges; raise it (e.g. 2) for very high-resolution or noisy images.
  double blur_sigma = 1.0;
  /// Canny thresholds on the Sobel L2 magnitude; <= 0 chooses them automatically from the image (below).
  double high_threshold = 0.0;
  double low_threshold = 0.0;
  /// Automatic high threshold: this percentile of the gradient magnitude over all pixels ...
  double auto_high_percentile = 0.85;
  /// ... but at least this many times the median magnitude (textured images) ...
  double auto_high_median_factor = 3.0;
  /// ... and at least this absolute floor (a step of ~10 grey levels gives ~40 with a 3x3 Sobel), so that
  /// flat or synthetic images do not turn noise into edges.
  double auto_high_floor = 40.0;
  /// Automatic low threshold as a fraction of the high one (Canny's usual 1:2 to 1:3).
  double auto_low_ratio = 0.4;
  /// Keep only 8-connected edge chains with at least this many pixels (0 keeps all): short chains are mostly
  /// texture (grass, gravel, foliage), which has no LiDAR counterpart.
  int min_chain_pixels = 15;
  /// Refine each edge pixel to sub-pixel along its gradient normal (parabola through the magnitude).
  bool subpixel = true;
};

struct ImageEdges {
  int width = 0, height = 0;
  std::vector<EdgePixel> pixels;  ///< in raster order
  double high_threshold = 0.0, low_threshold = 0.0;  ///< the thresholds used
};

/// Edge pixels of a grey or BGR (or BGRA) 8-bit image. Throws std::invalid_argument on an empty image or an
/// unsupported channel count.
ImageEdges detectImageEdges(const ImageU8& image, const ImageEdgeOptions& options = {});

/// A binary mask (255 on edge pixels) of the edges.
ImageU8 edgeMask(const ImageEdges& edges);

/// Distance in px from every pixel to the nearest edge pixel centre, and that edge's index in `pixels`
/// (-1 when the image has no edges; distance then +inf).
struct EdgeDistanceMap {
  ImageF distance;
  std::vector<std::int32_t> nearest;  ///< width * height, row-major

  std::int32_t nearestAt(int x, int y) const { return nearest[std::size_t(y) * distance.width + x]; }
};

/// cv::distanceTransform (5x5 mask, L2) with per-pixel labels over the edge mask.
EdgeDistanceMap edgeDistanceTransform(const ImageEdges& edges);

}  // namespace raves
