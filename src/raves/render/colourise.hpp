#pragma once
// Per-point colours sampled from the camera image, for a coloured cloud (writePly's rgb). Only points the camera
// actually sees are coloured: occlusion comes from the z-buffer of renderLidarImage through the real camera.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

struct ColouriseOptions {
  /// Splat radius of the occlusion z-buffer: it must bridge the gaps between scan lines in the image, or
  /// background points seen through those gaps would take the foreground's colour.
  int splat_radius = 3;
  double occlusion_margin = 0.05;
  std::array<std::uint8_t, 3> hidden_rgb = {128, 128, 128};  ///< neutral grey for points the camera does not see
};

struct PointColours {
  std::vector<std::array<std::uint8_t, 3>> rgb;  ///< red, green, blue per point
  std::vector<std::uint8_t> visible;             ///< 1 where the colour comes from the image, 0 for hidden_rgb
  std::size_t visible_count = 0;
};

/// Colours each point by bilinear sampling of `image` (BGR or grey) at its projection. Throws
/// std::invalid_argument when the image size differs from the camera's.
PointColours colourisePoints(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                             const Eigen::Isometry3d& T_camera_lidar, const ColouriseOptions& options = {});

}  // namespace raves
