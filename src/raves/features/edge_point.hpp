#pragma once
// A 3D edge point from the LiDAR cloud: where it is, which way the edge runs (when known) and how it was found.
#include <Eigen/Core>
#include <cstdint>

namespace raves {

enum class EdgeKind : std::uint8_t {
  PlaneIntersection,    ///< depth-continuous: the intersection line of two fitted planes
  DepthDiscontinuity,   ///< near side of a range jump along a ring (occlusion boundary / silhouette)
  NormalChange,         ///< sharp bend of the surface along a ring (crease) with no range jump
  Shadow,               ///< far side of a range jump (the occluded surface; not an image edge in general)
  IntensityChange,      ///< a reflectivity edge on a continuous surface (LiDAR intensity image, or along a ring)
};

struct EdgePoint3D {
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
  /// Unit direction of the edge line through the point, or zero when it could not be estimated.
  Eigen::Vector3f direction = Eigen::Vector3f::Zero();
  EdgeKind kind = EdgeKind::PlaneIntersection;
  /// Points found on one line share an id (a plane pair, or a chained silhouette); -1 when alone.
  std::int32_t line_id = -1;
  /// Index of the source point in the cloud for ring edges; -1 for sampled (synthesised) points.
  std::int64_t source_index = -1;

  bool hasDirection() const { return direction.squaredNorm() > 0.25f; }
};

}  // namespace raves
