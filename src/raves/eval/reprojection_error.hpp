#pragma once
// The paper's normalised reprojection error (Eq. 8-9): the board's 3D corners from the cloud, projected with
// the extrinsic and the intrinsics, against the corners detected in the image, each error weighted by the
// corner's distance from the LiDAR over the largest such distance, averaged over the corners.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "raves/core/camera.hpp"

namespace raves {

struct BoardReprojection {
  double nre_px = 0.0;   ///< mean of d(p) / d_max * |p - c|
  double mean_px = 0.0;  ///< plain mean of |p - c|
  double max_px = 0.0;
  std::vector<Eigen::Vector2d> projected;  ///< per 3D corner (in the matched order)
  std::vector<double> errors_px;
};

/// Both corner sets row by row, cols per row. The grid's symmetries (a board's order is ambiguous under
/// flips, and under transposes when square) are resolved by taking the ordering with the smallest mean error,
/// which for small errors pairs each projected corner with its nearest image corner, as the paper does.
/// Nothing when a corner does not project.
std::optional<BoardReprojection> boardReprojectionError(const std::vector<Eigen::Vector3d>& corners_lidar,
                                                        const std::vector<Eigen::Vector2d>& image_corners, int cols,
                                                        int rows, const CameraModel& camera,
                                                        const Eigen::Isometry3d& T_camera_lidar);

}  // namespace raves
