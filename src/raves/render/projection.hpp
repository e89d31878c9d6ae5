#pragma once
// A cloud projected through a camera: the step every renderer shares (LiDAR image, overlay, colourisation).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

/// Per point: the sub-pixel image position and the range (metres along the ray from the camera centre).
/// Points that do not image (behind the camera, outside [min_range, max_range], off the image) have range 0.
struct ProjectedCloud {
  std::vector<Eigen::Vector2f> pixel;
  std::vector<float> range;

  bool visible(std::size_t i) const { return range[i] > 0.0f; }
  /// The pixel whose centre (integer coordinates) is nearest; only for visible points.
  Eigen::Vector2i nearestPixel(std::size_t i) const {
    return {int(std::floor(pixel[i].x() + 0.5f)), int(std::floor(pixel[i].y() + 0.5f))};
  }
};

/// Projects in parallel; the result does not depend on the number of threads.
ProjectedCloud projectCloud(const PointCloud& cloud, const CameraModel& camera, const Eigen::Isometry3d& T_camera_lidar,
                            double min_range = 0.1, double max_range = 1e9);

}  // namespace raves
