#include "raves/eval/reprojection_error.hpp"

#include <algorithm>
#include <limits>

namespace raves {

std::optional<BoardReprojection> boardReprojectionError(const std::vector<Eigen::Vector3d>& corners_lidar,
                                                        const std::vector<Eigen::Vector2d>& image_corners, int cols,
                                                        int rows, const CameraModel& camera,
                                                        const Eigen::Isometry3d& T_camera_lidar) {
  const std::size_t n = std::size_t(cols) * rows;
  if (corners_lidar.size() != n || image_corners.size() != n) return std::nullopt;
  std::vector<Eigen::Vector2d> projected;
  double d_max = 0.0;
  for (const auto& p : corners_lidar) {
    const auto px = camera.project(T_camera_lidar * p);
    if (!px) return std::nullopt;
    projected.push_back(*px);
    d_max = std::max(d_max, p.norm());
  }

  BoardReprojection best;
  best.mean_px = std::numeric_limits<double>::infinity();
  for (int transpose = 0; transpose < (cols == rows ? 2 : 1); ++transpose)
    for (int flip_c = 0; flip_c < 2; ++flip_c)
      for (int flip_r = 0; flip_r < 2; ++flip_r) {
        BoardReprojection candidate;
        double weighted = 0.0, plain = 0.0;
        for (int r = 0; r < rows; ++r)
          for (int c = 0; c < cols; ++c) {
            int rr = flip_r ? rows - 1 - r : r, cc = flip_c ? cols - 1 - c : c;
            if (transpose) std::swap(rr, cc);
            const std::size_t k3 = std::size_t(rr) * cols + cc, k2 = std::size_t(r) * cols + c;
            const double e = (projected[k3] - image_corners[k2]).norm();
            candidate.projected.push_back(projected[k3]);
            candidate.errors_px.push_back(e);
            weighted += corners_lidar[k3].norm() / d_max * e;
            plain += e;
            candidate.max_px = std::max(candidate.max_px, e);
          }
        candidate.nre_px = weighted / double(n);
        candidate.mean_px = plain / double(n);
        if (candidate.mean_px < best.mean_px) best = std::move(candidate);
      }
  return best;
}

}  // namespace raves
