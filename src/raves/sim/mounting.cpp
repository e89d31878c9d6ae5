#include "raves/sim/mounting.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

namespace {

// The bearings of the imaged pixels of a 64 x 48 grid: the sample the overlap is measured on.
std::vector<Eigen::Vector3d> gridBearings(const CameraModel& camera) {
  constexpr int kCols = 64, kRows = 48;
  std::vector<Eigen::Vector3d> bearings;
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kCols; ++i) {
      const Eigen::Vector2d px((i + 0.5) * camera.width() / kCols - 0.5, (j + 0.5) * camera.height() / kRows - 0.5);
      if (const auto bearing = camera.unproject(px)) bearings.push_back(*bearing);
    }
  return bearings;
}

// The overlap for R_camera_lidar, or any value below `floor` as soon as it can no longer reach `floor`.
double overlapOrBelow(const std::vector<Eigen::Vector3d>& bearings, const LidarModel& lidar, const Eigen::Matrix3d& R_camera_lidar,
                      double floor) {
  if (bearings.empty()) return 0.0;
  const auto n = bearings.size(), needed = std::size_t(std::ceil(floor * double(n)));
  const Eigen::Matrix3d& R = R_camera_lidar;
  const FieldOfView fov(lidar);
  std::size_t covered = 0;
  for (std::size_t i = 0; i < n; ++i) {
    // R^T b written out: 20000 draws of thousands of bearings, and sanitizer builds do not inline Eigen's products.
    const Eigen::Vector3d& b = bearings[i];
    const Eigen::Vector3d in_lidar(R(0, 0) * b.x() + R(1, 0) * b.y() + R(2, 0) * b.z(), R(0, 1) * b.x() + R(1, 1) * b.y() + R(2, 1) * b.z(),
                                   R(0, 2) * b.x() + R(1, 2) * b.y() + R(2, 2) * b.z());
    if (fov.contains(in_lidar)) ++covered;
    if (covered + (n - i - 1) < needed) return double(covered) / double(n);  // cannot reach `floor` any more
  }
  return double(covered) / double(n);
}

}  // namespace

double overlapFraction(const CameraModel& camera, const LidarModel& lidar, const Eigen::Matrix3d& R_camera_lidar) {
  return overlapOrBelow(gridBearings(camera), lidar, R_camera_lidar, 0.0);
}

Mounting randomMounting(const CameraModel& camera, const LidarModel& lidar, double min_overlap, Rng& rng,
                        bool lower_when_unreachable) {
  constexpr int kDraws = 20000;
  const std::vector<Eigen::Vector3d> bearings = gridBearings(camera);
  double best = 0;
  for (int attempt = 1; attempt <= 2 * kDraws; ++attempt) {
    if (attempt == kDraws + 1) {
      if (!lower_when_unreachable || best <= 0) break;  // nothing to lower to: the error names the best
      min_overlap = 0.8 * best;
    }
    // Normalised 4D Gaussians are uniform on the unit quaternions, hence on SO(3).
    Eigen::Quaterniond q(rng.gaussian(), rng.gaussian(), rng.gaussian(), rng.gaussian());
    q.normalize();
    Eigen::Vector3d t;
    do t = Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
    while (t.norm() > 0.5);
    // Exact whenever it matters, above the best so far (below the target until it is lowered): the error message
    // names it.
    const double overlap = overlapOrBelow(bearings, lidar, q.toRotationMatrix(), std::min(best, min_overlap));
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
  throw InputError("--min-overlap", "no random mounting of this camera and LiDAR reaches it; the best of " +
                                        std::to_string(kDraws) + " draws was " + std::string(best_text));
}

}  // namespace raves::sim
