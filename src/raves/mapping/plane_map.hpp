#pragma once
// The registration target: map points with a local plane (normal) each, fitted by PCA over their nearest
// neighbours, in a KD-tree, so that a query point finds the plane it should lie on.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

namespace raves::mapping {

struct PlaneFitOptions {
  int neighbours = 12;
  float max_radius_m = 1.5f;  ///< neighbours farther than this are not fitted
  float max_thickness = 0.1f;  ///< reject non-planar patches: smallest / middle eigenvalue ratio above this
  /// Reject (nearly) collinear neighbours, which fix no normal: middle / largest eigenvalue ratio below this.
  /// A spinning LiDAR's neighbours often lie on one ring.
  float min_spread = 0.05f;
};

struct MapPlane {
  Eigen::Vector3f point;   ///< the map point
  Eigen::Vector3f normal;  ///< unit
};

class PlaneMap {
 public:
  explicit PlaneMap(std::vector<Eigen::Vector3f> points, const PlaneFitOptions& options = {});
  ~PlaneMap();
  PlaneMap(PlaneMap&&) noexcept;
  PlaneMap& operator=(PlaneMap&&) noexcept;

  std::size_t size() const;
  std::size_t planeCount() const;  ///< points with a usable plane
  /// The plane of the map point nearest to `query` within `max_distance`, when that point has one.
  std::optional<MapPlane> nearestPlane(const Eigen::Vector3f& query, float max_distance) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace raves::mapping
