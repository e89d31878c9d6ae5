#pragma once
// The LiDAR points drawn on the camera image: the quickest visual check of an extrinsic (depth edges should sit
// on image edges).
#include <Eigen/Geometry>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

enum class OverlayColour { Depth, Intensity };

struct OverlayOptions {
  /// Intensity falls back to depth for clouds without an intensity channel.
  OverlayColour colour = OverlayColour::Depth;
  int dot_radius = 1;  ///< 0: one pixel per point
  double min_depth = 0.1;
  double max_depth = 1e9;
};

/// A BGR copy of `image` (grey is expanded) with the points on it, coloured by inverse depth (near red, far blue)
/// or intensity on the turbo colormap, stretched between the 2nd and 98th percentiles of the visible points.
/// Points are drawn far to near, so that near points stay on top. Throws std::invalid_argument when the
/// image size differs from the camera's.
ImageU8 drawOverlay(const ImageU8& image, const PointCloud& cloud, const CameraModel& camera,
                    const Eigen::Isometry3d& T_camera_lidar, const OverlayOptions& options = {});

}  // namespace raves
