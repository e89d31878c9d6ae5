#pragma once
// The virtual cameras the matching route renders the cloud through: pinholes at the LiDAR origin whose angular
// resolution is the camera's, so that features have the same scale in the LiDAR image and the photo.
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/point_cloud.hpp"
#include "raves/render/virtual_camera.hpp"

namespace raves {

struct MatchingViewOptions {
  double panorama_above_deg = 180.0;  ///< more azimuth than this: several views around the horizon
  int panorama_views = 6;
  double panorama_view_fov_deg = 90.0;
  int max_view_size = 2000;           ///< px, either direction; the focal length shrinks to respect it
};

/// Radians per pixel at the camera's image centre (along x).
double pixelAngleRad(const CameraModel& camera);

/// One pinhole over the covered azimuth of a narrow cloud, or `panorama_views` around the horizon of a wide one;
/// each as tall as the cloud's elevation extent (99th percentile, at most 60 degrees either way) needs.
/// Nothing for an empty cloud.
std::vector<VirtualCamera> matchingViews(const PointCloud& cloud, const CameraModel& camera,
                                         const MatchingViewOptions& options = {});

}  // namespace raves
