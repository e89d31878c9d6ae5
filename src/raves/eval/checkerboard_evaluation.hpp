#pragma once
// NRE of an extrinsic from one cloud and image with a checkerboard in view: the corners in the image, the
// board in the cloud (seeded by the cloud points that project inside the image board with the extrinsic under
// test; only the seeding uses it, the board found does not depend on it), the reprojection error.
#include <Eigen/Geometry>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"
#include "raves/eval/board_in_cloud.hpp"
#include "raves/eval/checkerboard.hpp"
#include "raves/eval/reprojection_error.hpp"

namespace raves {

struct CheckerboardEvaluation {
  std::vector<Eigen::Vector2d> image_corners;
  BoardInCloud board;
  BoardReprojection reprojection;
};

/// Throws InputError naming "--image" when the board is not found in the image, "--cloud" when not in the cloud.
CheckerboardEvaluation evaluateCheckerboard(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                                            const Eigen::Isometry3d& T_camera_lidar, const CheckerboardSpec& spec);

/// The board in the cloud alone, seeded with `T_camera_lidar` from the image corners (for reuse across extrinsics).
BoardInCloud locateBoard(const PointCloud& cloud, const std::vector<Eigen::Vector2d>& image_corners,
                         const CameraModel& camera, const Eigen::Isometry3d& T_camera_lidar,
                         const CheckerboardSpec& spec);

}  // namespace raves
