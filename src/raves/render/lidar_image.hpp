#pragma once
// The paper's LiDAR intensity image and its pixel-to-points map (Upsilon): a cloud seen through a (real or
// virtual) camera at a pose, z-buffered so that occluded points do not win a pixel.
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

enum class IntensityNormalisation { None, MinMax, HistogramEqualisation };

struct LidarImageOptions {
  IntensityNormalisation normalisation = IntensityNormalisation::HistogramEqualisation;
  /// A point covers a disc of this radius in pixels (0: one pixel); larger radii make sparse scans solid.
  int splat_radius = 0;
  /// Points farther than the pixel's nearest by more than this fraction of its depth are occluded.
  double occlusion_margin = 0.05;
  /// Fill empty pixels from neighbours within this radius (0: no hole filling). Filled pixels map to no points.
  int fill_holes_radius = 0;
  double min_depth = 0.1;
  double max_depth = 1e9;
};

struct LidarImage {
  ImageF intensity;  ///< normalised to 0..1; 0 where no point falls
  ImageF depth;      ///< metres along the ray; 0 where no point falls
  /// Pixel-to-points map in compressed-row form: the points of pixel (x, y) are
  /// point_indices[offsets[i] .. offsets[i+1]) with i = y * width + x, nearest first, occluded ones left out.
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> point_indices;

  std::span<const std::uint32_t> pointsAt(int x, int y) const {
    const std::size_t i = std::size_t(y) * intensity.width + x;
    return {point_indices.data() + offsets[i], point_indices.data() + offsets[i + 1]};
  }
};

/// Renders `cloud` through `camera` placed at `T_camera_lidar` (identity: a virtual camera at the LiDAR).
/// A point is listed at every pixel of its splat where it is not occluded. A pixel's intensity is the mean over its
/// listed points of the intensity brought to 0..1 (0..1, 0..255 and wider sensor ranges are recognised); a cloud
/// without intensity is shaded by inverse range instead. Normalisation is over the pixels with points, before
/// hole filling. Parallel, and deterministic: the result does not depend on the number of threads.
LidarImage renderLidarImage(const PointCloud& cloud, const CameraModel& camera, const Eigen::Isometry3d& T_camera_lidar,
                            const LidarImageOptions& options = {});

}  // namespace raves
