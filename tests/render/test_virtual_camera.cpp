#include <gtest/gtest.h>

#include <cmath>

#include "raves/core/transform.hpp"
#include "raves/render/virtual_camera.hpp"

using namespace raves;

namespace {

Eigen::Vector3d horizon(double azimuth_deg, double elevation_deg = 0.0) {
  const double a = azimuth_deg * kDegToRad, e = elevation_deg * kDegToRad;
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}

std::optional<Eigen::Vector2d> see(const VirtualCamera& view, const Eigen::Vector3d& p_lidar) {
  const auto px = view.camera->project(view.T_camera_lidar * p_lidar);
  if (px && view.camera->inImage(*px)) return px;
  return std::nullopt;
}

PointCloud arcCloud(double from_deg, double to_deg) {
  PointCloud cloud;
  for (double a = from_deg; a <= to_deg; a += 0.2)
    for (double e = -15; e <= 15; e += 2) cloud.points.push_back((12.0 * horizon(a, e)).cast<float>());
  return cloud;
}

}  // namespace

TEST(VirtualCamera, ForwardPinholeHasRightAndUpWhereTheImageSaysSo) {
  const VirtualCamera view = virtualPinhole(Eigen::Vector3d::UnitX(), 90.0, 200, 100);
  EXPECT_TRUE(view.T_camera_lidar.translation().isZero());
  EXPECT_NEAR(view.T_camera_lidar.linear().determinant(), 1.0, 1e-12);
  const auto centre = see(view, {10, 0, 0});
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 99.5, 1e-9);
  EXPECT_NEAR(centre->y(), 49.5, 1e-9);
  const auto right = see(view, {10, -1, 0});  // LiDAR -y is to the right
  ASSERT_TRUE(right);
  EXPECT_GT(right->x(), 99.5);
  const auto up = see(view, {10, 0, 1});
  ASSERT_TRUE(up);
  EXPECT_LT(up->y(), 49.5);
  // 45 degrees off-axis lands on the image's edge for a 90-degree field of view.
  const auto edge = view.camera->project(view.T_camera_lidar * Eigen::Vector3d(10, 10, 0));
  ASSERT_TRUE(edge);
  EXPECT_NEAR(edge->x(), -0.5, 1e-9);
  EXPECT_FALSE(see(view, {-10, 0, 0}));
}

TEST(VirtualCamera, LooksStraightUpWithoutDegenerating) {
  const Eigen::Matrix3d R = lookAlong(Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(R.allFinite());
  EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(VirtualCamera, HorizonViewsCoverEveryAzimuthOnce) {
  const auto views = horizonViews(6, 320, 160);
  ASSERT_EQ(views.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    const auto centre = see(views[k], 10 * horizon(60.0 * k));
    ASSERT_TRUE(centre) << k;
    EXPECT_NEAR(centre->x(), 159.5, 1e-6) << k;
  }
  for (double a = -179.75; a < 180; a += 0.5) {
    int seen = 0;
    for (const auto& view : views) seen += bool(see(view, 10 * horizon(a, 5.0)));
    EXPECT_EQ(seen, 1) << "azimuth " << a;  // tiled exactly: neither a gap nor an overlap
  }
  const auto overlapping = horizonViews(8, 320, 160, 60.0);
  int seen_at_seam = 0;
  for (const auto& view : overlapping) seen_at_seam += bool(see(view, 10 * horizon(22.5)));
  EXPECT_EQ(seen_at_seam, 2);
}

TEST(VirtualCamera, AzimuthCoverageOfArcsAndFullSweeps) {
  // 1-degree bins: each end of an arc may round out by up to a bin.
  const AzimuthCoverage front = azimuthCoverage(arcCloud(-35, 35));
  EXPECT_NEAR(front.coverage_deg, 70, 2.0);
  EXPECT_NEAR(front.centre_deg, 0, 1.0);
  const AzimuthCoverage back = azimuthCoverage(arcCloud(150, 230));  // across the +-180 seam
  EXPECT_NEAR(back.coverage_deg, 80, 2.0);
  EXPECT_NEAR(std::abs(back.centre_deg), 170, 1.0);
  EXPECT_NEAR(azimuthCoverage(arcCloud(-180, 180)).coverage_deg, 360, 1e-9);
  EXPECT_EQ(azimuthCoverage(PointCloud{}).coverage_deg, 0.0);
}

TEST(VirtualCamera, ChoosesAPinholeForANarrowCloudAndAPanoramaForASweep) {
  const PointCloud left = arcCloud(60, 120);
  const VirtualCamera pinhole = chooseVirtualCamera(left);
  ASSERT_EQ(pinhole.camera->name(), "pinhole");
  const auto centre = see(pinhole, 10 * horizon(90));  // it looks left, at the middle of the arc
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 0.5 * (pinhole.camera->width() - 1), 9.0);  // within a degree (f = 512 px)
  for (const auto& p : left.points) EXPECT_TRUE(see(pinhole, p.cast<double>()));

  const VirtualCamera panorama = chooseVirtualCamera(arcCloud(-180, 180));
  ASSERT_EQ(panorama.camera->name(), "equirectangular");
  EXPECT_EQ(panorama.camera->height() * 2, panorama.camera->width());
  const auto forward = see(panorama, {10, 0, 0});
  ASSERT_TRUE(forward);
  EXPECT_NEAR(forward->x(), 0.5 * panorama.camera->width() - 0.5, 1e-6);
  EXPECT_NEAR(forward->y(), 0.5 * panorama.camera->height() - 0.5, 1e-6);
  const auto up_left = see(panorama, 10 * horizon(90, 20));
  ASSERT_TRUE(up_left);
  EXPECT_LT(up_left->x(), forward->x());  // left of forward, as in the pinhole
  EXPECT_LT(up_left->y(), forward->y());
}
