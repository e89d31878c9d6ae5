#pragma once
// A 2D KD-tree over image edge pixels, for associating projected LiDAR edge points with image edges:
// the nearest edge pixels of a query, and the local line (point + normal) fitted through them by PCA.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace raves {

struct ImageEdges;

struct EdgeNeighbour {
  std::uint32_t index = 0;  ///< into the indexed points
  float distance = 0.0f;    ///< px
};

/// A local 2D line through the nearest edge pixels.
struct LocalEdgeLine {
  Eigen::Vector2f point = Eigen::Vector2f::Zero();      ///< centroid of the neighbours
  Eigen::Vector2f normal = Eigen::Vector2f::Zero();     ///< unit, smallest-eigenvalue axis
  Eigen::Vector2f direction = Eigen::Vector2f::Zero();  ///< unit, largest-eigenvalue axis
  float rms = 0.0f;        ///< RMS distance of the neighbours from the line (px)
  float linearity = 0.0f;  ///< 1 - lambda_min / lambda_max, in [0, 1]; 1 for collinear neighbours
  int count = 0;           ///< neighbours used
  /// Signed distance of p from the line, along normal (the point-to-line residual).
  float signedDistance(const Eigen::Vector2f& p) const { return normal.dot(p - point); }
};

struct EdgeLineFitOptions {
  int k = 5;               ///< neighbours to fit (Yuan et al. use 5)
  float radius = 10.0f;    ///< only neighbours within this distance (px) of the query
  int min_count = 4;       ///< fewer neighbours within the radius: no line
  float min_linearity = 0.9f;  ///< reject corners and blobs (neighbours not on one line)
};

class EdgeIndex {
 public:
  explicit EdgeIndex(std::vector<Eigen::Vector2f> points);
  /// Indexes the (sub-pixel) positions of the edge pixels; indices match edges.pixels.
  explicit EdgeIndex(const ImageEdges& edges);
  ~EdgeIndex();
  EdgeIndex(EdgeIndex&&) noexcept;
  EdgeIndex& operator=(EdgeIndex&&) noexcept;

  std::size_t size() const;
  const std::vector<Eigen::Vector2f>& points() const;

  /// Up to k nearest points within `radius` px, nearest first (radius <= 0: no limit).
  std::vector<EdgeNeighbour> nearest(const Eigen::Vector2f& query, int k, float radius = 0.0f) const;
  /// All points within `radius` px, nearest first.
  std::vector<EdgeNeighbour> within(const Eigen::Vector2f& query, float radius) const;
  /// The PCA line through the k nearest points within the radius, or nothing when too few or not linear.
  std::optional<LocalEdgeLine> fitLine(const Eigen::Vector2f& query, const EdgeLineFitOptions& options = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// PCA line through a set of 2D points (at least 2); nothing for coincident points.
std::optional<LocalEdgeLine> fitLine2D(const std::vector<Eigen::Vector2f>& points);

}  // namespace raves
