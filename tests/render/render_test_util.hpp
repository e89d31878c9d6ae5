#pragma once
// Synthetic scenes shared by the render tests: points placed exactly on pixel centres of a known camera.
#include <Eigen/Geometry>

#include "raves/core/camera.hpp"
#include "raves/core/point_cloud.hpp"
#include "raves/core/transform.hpp"

namespace raves::test {

inline PinholeCamera smallPinhole() { return PinholeCamera(64, 48, 50.0, 50.0, 31.5, 23.5); }

/// A LiDAR-to-camera pose with a real rotation and offset, so that tests cannot pass with the identity.
inline Eigen::Isometry3d testPose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = fromRollPitchYaw({-1.6, 0.05, -1.5});
  T.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  return T;
}

/// Appends the LiDAR-frame point that `camera` at `T_camera_lidar` sees at pixel (x, y), `range` away
/// (with an intensity; tests of clouds without one clear the channel).
inline void addPointAtPixel(PointCloud& cloud, const CameraModel& camera, const Eigen::Isometry3d& T_camera_lidar,
                            double x, double y, double range, float intensity = 0.0f) {
  const Eigen::Vector3d bearing = *camera.unproject({x, y});
  cloud.points.push_back((T_camera_lidar.inverse() * (range * bearing)).cast<float>());
  cloud.intensity.push_back(intensity);
}

}  // namespace raves::test
