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
  /// Gaussian blur (px) of the LiDAR intensity image before edge detection.
  double blur_sigma_px = 1.0;
  /// Edge pixels whose 5x5 neighbourhood spans more than `max_depth_spread` of their depth, or has a jump (between
  /// its sorted depths) of more than `max_depth_gap`, straddle an occlusion boundary: their depth is ambiguous (and
  /// the depth edges cover them), so they are dropped. The spread alone suits a static rig's scans; the gap alone
  /// a map whose points scatter about their surfaces by the registration error.
  double max_depth_spread = 0.03;
  double max_depth_gap = 0.03;
  /// Keep at most this many edge points (evenly over the detected ones).
  std::size_t max_points = 20000;

  /// For a map (or merged scans) of a spinning LiDAR: it renders with faint stripes where its rings differ slightly
  /// in intensity (range, incidence), which a 2 px blur removes, and its points scatter about their surfaces by the
  /// registration error, which only the depth's jumps tell from an occlusion. (On a simulated VLP-16 map the 3 %
  /// spread dropped three edge pixels in four, every outline of its pictures and doors among them.)
  static IntensityEdgeOptions spinningMap();
};

/// Intensity edge points (kind IntensityChange) of a cloud that carries intensity; none without intensity.
std::vector<EdgePoint3D> extractIntensityEdges(const PointCloud& cloud, const IntensityEdgeOptions& options = {});

}  // namespace raves
