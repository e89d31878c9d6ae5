#pragma once
// Virtual cameras at the LiDAR origin: the views through which a cloud is rendered into a LiDAR image when the
// real camera's pose is not known yet. LiDAR frame: x forward, y left, z up; camera frame: x right, y down,
// z forward.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

struct VirtualCamera {
  std::unique_ptr<CameraModel> camera;
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();  ///< a pure rotation (same origin)
};

/// The rotation (LiDAR axes to camera axes) of a camera looking along `direction_lidar`, image up as close to
/// LiDAR +z as the direction allows (LiDAR +x for a camera looking straight up or down).
Eigen::Matrix3d lookAlong(const Eigen::Vector3d& direction_lidar);

/// A distortion-free pinhole with square pixels, principal point at the image centre, `horizontal_fov_deg`
/// (below 180) across the width.
VirtualCamera virtualPinhole(const Eigen::Vector3d& direction_lidar, double horizontal_fov_deg, int width, int height);

/// An equirectangular camera (360 x 180 degrees) whose image centre looks along `centre_direction_lidar`,
/// so its seam lies behind; height = width / 2 keeps pixels square in angle.
VirtualCamera virtualEquirectangular(int width, const Eigen::Vector3d& centre_direction_lidar = Eigen::Vector3d::UnitX());

/// `count` pinholes around the horizon, the first looking forward, then turning left (counter-clockwise seen from
/// above); `horizontal_fov_deg` 0 tiles the circle exactly (360 / count each), more overlaps neighbours.
std::vector<VirtualCamera> horizonViews(int count, int width, int height, double horizontal_fov_deg = 0.0);

/// How much azimuth a cloud covers: 360 degrees less the widest empty gap, in 1-degree bins,
/// and the azimuth of the covered arc's middle (degrees, counter-clockwise from LiDAR +x).
struct AzimuthCoverage {
  double coverage_deg = 0.0;
  double centre_deg = 0.0;
};
AzimuthCoverage azimuthCoverage(const PointCloud& cloud);

struct VirtualCameraOptions {
  std::optional<Eigen::Vector3d> direction;  ///< LiDAR frame; nothing: the middle of the cloud's azimuth coverage
  double horizontal_fov_deg = 90.0;
  int width = 1024;   ///< of the pinhole, and of the equirectangular image
  int height = 512;   ///< of the pinhole
  /// Clouds covering more azimuth than this get an equirectangular camera, since a pinhole cannot hold them.
  double panorama_above_deg = 180.0;
};

/// A pinhole for a cloud of limited field of view (solid-state LiDARs, crops), an equirectangular camera for a
/// spinning LiDAR's 360-degree sweep.
VirtualCamera chooseVirtualCamera(const PointCloud& cloud, const VirtualCameraOptions& options = {});

}  // namespace raves
