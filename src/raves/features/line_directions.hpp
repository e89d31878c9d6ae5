#pragma once
// Dominant 3D directions of the lines a scene is built from: vanishing directions of an image's line segments
// (camera frame) and the directions most LiDAR edges run along (LiDAR frame). Man-made scenes and tree trunks
// share a few such directions (vertical above all) between both sensors, which pins two of the three rotation
// axes before any search.
#include <Eigen/Core>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/features/line_segments.hpp"

namespace raves {

struct LineDirection {
  Eigen::Vector3d direction;  ///< unit, sign arbitrary
  double support = 0.0;       ///< total weight of the lines along it
};

/// Unsigned directions that the most weight supports, strongest first, each at least `min_separation_deg` from
/// the others. Constraints are line directions (a line agrees when parallel to v within `tolerance_deg`) or,
/// with `constraints_are_normals`, normals of planes holding the line (agrees when v lies in the plane).
std::vector<LineDirection> dominantDirections(const std::vector<Eigen::Vector3d>& constraints,
                                              const std::vector<double>& weights, bool constraints_are_normals,
                                              int count, double tolerance_deg, double min_separation_deg = 20.0);

/// Vanishing directions of image line segments: each segment spans a plane through the camera centre, and a
/// direction shared by many segments lies in all their planes. Segments are weighted by length.
std::vector<LineDirection> vanishingDirections(const std::vector<LineSegment2D>& segments, const CameraModel& camera,
                                               int count = 3);

/// Segments long enough for a vanishing direction (3 % of the image width: shorter ones bend it by degrees).
std::vector<LineSegment2D> vanishingSegments(const ImageU8& image);

/// Directions many 3D edges run along (edges without a direction are skipped).
std::vector<LineDirection> edgeDirections(const std::vector<Eigen::Vector3f>& directions, int count = 3);

}  // namespace raves
