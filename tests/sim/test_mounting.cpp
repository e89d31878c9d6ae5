// Random mountings: uniform rotations including large ones, translations within 0.5 m, and an overlap of at
// least the requested fraction, checked against the LiDAR's actual firing directions.
#include <gtest/gtest.h>

#include <set>

#include "raves/core/error.hpp"
#include "raves/core/transform.hpp"
#include "raves/sim/camera_sim.hpp"
#include "raves/sim/mounting.hpp"

namespace raves::sim {
namespace {

// Fraction of 16 x 12 image cells that receive at least one firing direction of a full scan pattern.
double cellsReachedByFirings(const CameraModel& camera, const LidarModel& lidar, const Eigen::Matrix3d& R_camera_lidar) {
  const double seconds = lidar.spinning ? lidar.sweepSeconds() : 1.0;
  std::set<std::pair<int, int>> reached;
  for (const Emission& e : emissions(lidar, 0.0, seconds)) {
    const auto px = camera.project(R_camera_lidar * e.direction.cast<double>());
    if (!px || !camera.inImage(*px)) continue;
    reached.insert({int(px->x() * 16 / camera.width()), int(px->y() * 12 / camera.height())});
  }
  return reached.size() / 192.0;
}

TEST(Mounting, DefaultLooksAlongLidarX) {
  const Eigen::Isometry3d T = defaultMounting();
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_LT(T.translation().norm(), 0.2);
  const auto camera = makeCamera(CameraKind::Pinhole, 0.25);
  EXPECT_GT(overlapFraction(*camera, lidarModel(LidarKind::LivoxAvia), T.linear()), 0.85);
}

TEST(Mounting, RandomMountingsMeetTheOverlapRule) {
  const auto camera = makeCamera(CameraKind::Pinhole, 0.25);
  double largest_angle = 0;
  for (LidarKind kind : {LidarKind::LivoxAvia, LidarKind::Vlp16, LidarKind::Os1_128}) {
    const LidarModel lidar = lidarModel(kind);
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      Rng rng(seed);
      const Mounting m = randomMounting(*camera, lidar, 0.5, rng);
      EXPECT_GE(m.overlap, 0.5);
      EXPECT_LE(m.T_camera_lidar.translation().norm(), 0.5);
      EXPECT_NEAR(m.T_camera_lidar.linear().determinant(), 1.0, 1e-9);
      // Independent check: the LiDAR's own firings land on most of the image (cells at the overlap's
      // border may be missed, hence the margin).
      EXPECT_GT(cellsReachedByFirings(*camera, lidar, m.T_camera_lidar.linear()), 0.5 - 0.15) << lidarKindName(kind);
      largest_angle = std::max(largest_angle, rotationAngleDeg(m.T_camera_lidar.linear() * defaultMounting().linear().transpose()));
    }
  }
  EXPECT_GT(largest_angle, 90.0);  // far from the default mounting: large rotations occur
}

TEST(Mounting, UnreachableOverlapIsAnInputError) {
  const auto camera = makeCamera(CameraKind::Fisheye, 0.1);
  Rng rng(1);
  EXPECT_THROW(randomMounting(*camera, lidarModel(LidarKind::Vlp16), 0.99, rng), InputError);
}

TEST(Mounting, AnUnreachableOverlapMayBeLoweredToMostOfTheBestReached) {
  // A 190-degree fisheye beside a 70-degree Livox-like LiDAR: at most about a fifth of its image is covered.
  const auto camera = makeCamera(CameraKind::Fisheye, 0.1);
  const LidarModel lidar = lidarModel(LidarKind::LivoxAvia);
  Rng strict(2);
  EXPECT_THROW(randomMounting(*camera, lidar, 0.5, strict), InputError);
  Rng lowered(2);
  const Mounting m = randomMounting(*camera, lidar, 0.5, lowered, true);
  EXPECT_GT(m.attempts, 20000);
  EXPECT_LT(m.overlap, 0.3);
  EXPECT_GT(m.overlap, 0.1);
  EXPECT_NEAR(overlapFraction(*camera, lidar, m.T_camera_lidar.linear()), m.overlap, 1e-12);
  // Where the rule can be met, the lowering changes nothing.
  const auto pinhole = makeCamera(CameraKind::Pinhole, 0.1);
  Rng a(3), b(3);
  EXPECT_TRUE(randomMounting(*pinhole, lidar, 0.5, a).T_camera_lidar.isApprox(
      randomMounting(*pinhole, lidar, 0.5, b, true).T_camera_lidar, 0.0));
}

}  // namespace
}  // namespace raves::sim
