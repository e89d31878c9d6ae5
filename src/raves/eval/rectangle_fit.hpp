#pragma once
// A rectangle fitted to the outline of a planar point set seen by a scanning LiDAR: the convex-hull vertices
// are scan-line ends, which lie on the board's edges, so the rectangle that puts them on its boundary is the
// board (a bounding box would shrink it to the outermost scan lines).
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace raves {

struct FittedRectangle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();  ///< unit direction of the side of length size.x()
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  double rms = 0.0;  ///< RMS distance of the outline vertices from the boundary
};

/// Fits to the convex hull of `points` (at least 3). With `size` known only the pose is fitted, else the size too.
std::optional<FittedRectangle> fitRectangle(const std::vector<Eigen::Vector2d>& points,
                                            const std::optional<Eigen::Vector2d>& size = std::nullopt);

}  // namespace raves
