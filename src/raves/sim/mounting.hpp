#pragma once
// Where the camera sits on the LiDAR. Overlap, the rule random mountings must satisfy, is defined as the
// fraction of the image's imaged pixels (those the lens model has a bearing for) whose viewing direction,
// rotated into the LiDAR frame, lies inside the LiDAR's field of view. The translation (at most 0.5 m) is
// ignored: it shifts directions by under 6 degrees at 5 m and less beyond.
#include <Eigen/Geometry>

#include "raves/core/camera.hpp"
#include "raves/sim/lidar_models.hpp"
#include "raves/sim/random.hpp"

namespace raves::sim {

/// A plausible rig: the camera looks along LiDAR x (image right = LiDAR -y, image down = LiDAR -z), mounted
/// 12 cm below, 8 cm ahead and 6 cm to the right of the LiDAR. Returns T_camera_lidar.
Eigen::Isometry3d defaultMounting();

/// The overlap of `camera` and `lidar` for a rotation R_camera_lidar, from a 64 x 48 grid of pixels.
double overlapFraction(const CameraModel& camera, const LidarModel& lidar, const Eigen::Matrix3d& R_camera_lidar);

struct Mounting {
  Eigen::Isometry3d T_camera_lidar;
  double overlap = 0;
  int attempts = 0;
};

/// A rotation drawn uniformly from SO(3) and a translation uniformly from the 0.5 m ball, redrawn until the
/// overlap is at least `min_overlap`. Throws InputError when 20000 draws do not reach it (naming the best), unless
/// `lower_when_unreachable`: the rule then becomes 80 % of the best overlap those draws reached (a fisheye
/// beside a LiDAR of narrower view is never half covered), and the drawing goes on.
Mounting randomMounting(const CameraModel& camera, const LidarModel& lidar, double min_overlap, Rng& rng,
                        bool lower_when_unreachable = false);

}  // namespace raves::sim
