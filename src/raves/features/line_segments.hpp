#pragma once
// 2D line segments of an image (OpenCV's LSD), with the geometry the point-to-line residuals need.
#include <Eigen/Core>
#include <vector>

#include "raves/core/image.hpp"

namespace raves {

struct LineSegment2D {
  Eigen::Vector2f a = Eigen::Vector2f::Zero(), b = Eigen::Vector2f::Zero();  ///< endpoints (px)
  float width = 1.0f;  ///< LSD's estimate of the line's width (px)

  Eigen::Vector2f midpoint() const { return 0.5f * (a + b); }
  float length() const { return (b - a).norm(); }
  /// Unit direction from a to b.
  Eigen::Vector2f direction() const;
  /// Unit normal (direction rotated +90 degrees: (-dy, dx)).
  Eigen::Vector2f normal() const;
  /// Signed distance of p from the infinite line, along normal().
  float signedDistance(const Eigen::Vector2f& p) const { return normal().dot(p - a); }
  /// Distance of p from the segment (clamped to the endpoints).
  float distanceToSegment(const Eigen::Vector2f& p) const;
};

struct LineSegmentOptions {
  /// Drop segments shorter than this (px). 20 px keeps building and object outlines in a 1-2 Mpx image and
  /// drops most texture fragments; scale it with the image width for very large images.
  float min_length = 20.0f;
  /// Gaussian pre-blur sigma in px (0: none); LSD has its own 0.8 scaling, so keep this small.
  double blur_sigma = 0.0;
  /// Merge collinear fragments (see below) after detection.
  bool merge_collinear = false;
  float merge_max_angle_deg = 2.0f;    ///< fragments within this angle ...
  float merge_max_offset_px = 1.5f;    ///< ... whose endpoints lie this close to the other's line ...
  float merge_max_gap_px = 10.0f;      ///< ... and whose gap along the line is at most this
};

/// Line segments of a grey or BGR 8-bit image, longest first. Throws std::invalid_argument on an empty image.
std::vector<LineSegment2D> detectLineSegments(const ImageU8& image, const LineSegmentOptions& options = {});

/// Greedy merging of collinear, nearly touching fragments (longest first; repeated until nothing merges).
std::vector<LineSegment2D> mergeCollinearSegments(std::vector<LineSegment2D> segments, float max_angle_deg,
                                                  float max_offset_px, float max_gap_px);

}  // namespace raves
