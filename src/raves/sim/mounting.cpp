#include "raves/sim/mounting.hpp"

#include <cstdio>
#include <string>

#include "raves/core/error.hpp"

namespace raves::sim {

Eigen::Isometry3d defaultMounting() {
  Eigen::Matrix3d R_lidar_camera;
  R_lidar_camera.col(0) = Eigen::Vector3d(0, -1, 0);
  R_lidar_camera.col(1) = Eigen::Vector3d(0, 0, -1);
  R_lidar_camera.col(2) = Eigen::Vector3d(1, 0, 0);
  Eigen::Isometry3d T_lidar_camera = Eigen::Isometry3d::Identity();
  T_lidar_camera.linear() = R_lidar_camera;
  T_lidar_camera.translation() = Eigen::Vector3d(0.08, -0.06, -0.12);
  return T_lidar_camera.inverse();
}

double overlapFraction(const CameraModel& camera, const LidarModel& lidar, const Eigen::Matrix3d& R_camera_lidar) {
  constexpr int kCols = 64, kRows = 48;
  int imaged = 0, covered = 0;
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kCols; ++i) {
      const Eigen::Vector2d px((i + 0.5) * camera.width() / kCols - 0.5, (j + 0.5) * camera.height() / kRows - 0.5);
      const auto bearing = camera.unproject(px);
      if (!bearing) continue;
      ++imaged;
      if (inFieldOfView(lidar, R_camera_lidar.transpose() * *bearing)) ++covered;
    }
  return imaged ? double(covered) / imaged : 0.0;
}

Mounting randomMounting(const CameraModel& camera, const LidarModel& lidar, double min_overlap, Rng& rng) {
  double best = 0;
  for (int attempt = 1; attempt <= 20000; ++attempt) {
    // Normalised 4D Gaussians are uniform on the unit quaternions, hence on SO(3).
    Eigen::Quaterniond q(rng.gaussian(), rng.gaussian(), rng.gaussian(), rng.gaussian());
    q.normalize();
    Eigen::Vector3d t;
    do t = Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
    while (t.norm() > 0.5);
    const double overlap = overlapFraction(camera, lidar, q.toRotationMatrix());
    best = std::max(best, overlap);
    if (overlap >= min_overlap) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = q.toRotationMatrix();
      T.translation() = t;
      return {T, overlap, attempt};
    }
  }
  char best_text[32];
  std::snprintf(best_text, sizeof best_text, "%.3f", best);
  throw InputError("--min-overlap", "no random mounting of this camera and LiDAR reaches it; the best of 20000 draws was " +
                                        std::string(best_text));
}

}  // namespace raves::sim
