#pragma once
// The checkerboard in a LiDAR cloud: its plane (RANSAC from points known to be near it, then every point of the
// cloud on that plane close to it), its outline (a rectangle fitted to the plane points) and the inner-corner
// grid placed in that outline by the known geometry.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/eval/checkerboard.hpp"

namespace raves {

struct BoardInCloud {
  std::vector<Eigen::Vector3d> corners;  ///< LiDAR frame, row by row (cols per row)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  ///< outline width x height (fitted or given)
  std::size_t points = 0;                           ///< board points used
  double plane_rms = 0.0;                           ///< m, of those points from the plane
  double outline_rms = 0.0;                         ///< m, of the outline vertices from the rectangle
};

/// `seeds`: indices of points that lie mostly on the board (e.g. those projecting inside its image); the
/// largest plane among them is the board. Nothing when no plane of board size is found. Deterministic.
std::optional<BoardInCloud> findBoardInCloud(const PointCloud& cloud, const std::vector<std::size_t>& seeds,
                                             const CheckerboardSpec& spec);

}  // namespace raves
