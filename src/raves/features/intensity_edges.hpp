#pragma once
// Intensity edges: where the LiDAR's reflectivity changes sharply on a continuous surface (paint, print,
// material boundaries). The cloud is rendered into a LiDAR intensity image through a virtual camera at the
// LiDAR origin, edges are detected in it like in a photo, and each edge pixel is lifted back to 3D through the
// rendered depth. They are the paper's intensity line features: most image edges of a textured scene are
// texture, not geometry, and only these can explain them.
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/features/edge_point.hpp"

namespace raves {

struct IntensityEdgeOptions {
  /// The rendering's pixel is this many times the cloud's mean angular point spacing (so most pixels hold a
  /// point), within [min_pixel_deg, max_pixel_deg].
  double pixel_per_spacing = 1.5;
  double min_pixel_deg = 0.05;
  double max_pixel_deg = 0.5;
  int max_width = 2048;
  /// Edge pixels whose 3x3 neighbourhood spans more than this fraction of its depth straddle an occlusion
  /// boundary: their depth is ambiguous (and the depth edges cover them), so they are dropped.
  double max_depth_spread = 0.03;
  /// Keep at most this many edge points (evenly over the detected ones).
  std::size_t max_points = 20000;
};

/// Intensity edge points (kind IntensityChange) of a cloud that carries intensity; none without intensity.
std::vector<EdgePoint3D> extractIntensityEdges(const PointCloud& cloud, const IntensityEdgeOptions& options = {});

}  // namespace raves
