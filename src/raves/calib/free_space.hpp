#pragma once
// The directions a solid-state LiDAR looked along and got no return from (sky, or beyond its range), within its
// field of view. A pose that puts the photo's sky where the LiDAR saw ground is wrong however well the edges of
// the rest align: a camera turned half a turn about its optical axis over a dense outdoor scan aligned its edges
// and intensities better than the truth did (simulated seed 7408).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "raves/core/point_cloud.hpp"

namespace raves {

class FreeSpace {
 public:
  enum class Ray : std::uint8_t { Outside, Return, Free };

  /// From the points of `cloud`, the LiDAR at its origin. Usable only where they lie in one cone narrower than
  /// `max_half_angle_deg` (a solid-state LiDAR's field of view); a spinning LiDAR's rings have no such bound.
  explicit FreeSpace(const PointCloud& cloud, double max_half_angle_deg = 60.0);
  FreeSpace() = default;  ///< unusable

  bool usable() const { return !rays_.empty(); }
  /// What the LiDAR got along `direction` (any length, LiDAR frame): Outside its field of view or when unusable.
  Ray along(const Eigen::Vector3d& direction) const;

  double halfAngleDeg() const { return half_angle_deg_; }
  double cellDeg() const { return cell_deg_; }

 private:
  /// The cell of a direction's gnomonic projection about the mean direction, or -1 outside the cone.
  int cellOf(const Eigen::Vector3d& direction) const;

  Eigen::Matrix3d R_view_lidar_ = Eigen::Matrix3d::Identity();  // the mean direction becomes +z
  double half_angle_deg_ = 0.0, cos_half_angle_ = 1.0;
  double cell_deg_ = 0.0, cell_tangent_ = 1.0, extent_tangent_ = 0.0;
  int cells_per_side_ = 0;
  std::vector<Ray> rays_;  // per cell
};

}  // namespace raves
