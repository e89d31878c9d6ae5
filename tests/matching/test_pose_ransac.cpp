#include <gtest/gtest.h>

#include <random>

#include "raves/core/transform.hpp"
#include "raves/matching/pose_ransac.hpp"

using namespace raves;

namespace {

struct Synthetic {
  std::vector<BearingCorrespondence> correspondences;
  std::vector<int> true_inliers;
};

/// Points 5-40 m in front of the camera within 50 degrees of its axis, with exact bearings, except that each is an
/// outlier with probability `outlier_fraction`: its bearing then at least 5 degrees off (so the inlier set is known).
Synthetic synthetic(const Eigen::Isometry3d& T_camera_lidar, int count, double outlier_fraction, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), depth(5.0, 40.0);
  auto bearingInCone = [&] {
    for (;;) {
      const Eigen::Vector3d b(unit(rng), unit(rng), 1.0);
      if (std::atan(std::hypot(b.x(), b.y())) < 50.0 * kDegToRad) return Eigen::Vector3d(b.normalized());
    }
  };
  Synthetic s;
  std::bernoulli_distribution is_outlier(outlier_fraction);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d b = bearingInCone();
    const Eigen::Vector3d p_camera = b * depth(rng);
    BearingCorrespondence c{T_camera_lidar.inverse() * p_camera, b};
    if (is_outlier(rng)) {
      do c.bearing_camera = bearingInCone();
      while (std::acos(std::clamp(c.bearing_camera.dot(b), -1.0, 1.0)) < 5.0 * kDegToRad);
    } else {
      s.true_inliers.push_back(i);
    }
    s.correspondences.push_back(c);
  }
  return s;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& axis_angle_deg, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = expSO3(axis_angle_deg * kDegToRad);
  T.translation() = t;
  return T;
}

double rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return rotationAngleDeg(a.linear().transpose() * b.linear());
}

}  // namespace

TEST(PoseRansac, AlignDirectionsRecoversARotationFromTwoPairs) {
  const Eigen::Matrix3d R = expSO3(Eigen::Vector3d(0.3, -2.0, 1.1));
  const Eigen::Vector3d a = Eigen::Vector3d(1, 0.2, 0).normalized(), b = Eigen::Vector3d(0.1, 1, 0.5).normalized();
  EXPECT_LT(rotationAngleDeg(alignDirections({a, b}, {R * a, R * b}).transpose() * R), 1e-9);
}

TEST(PoseRansac, PnPRecoversAPoseWithSixtyPercentOutliers) {
  const Eigen::Isometry3d truth = pose({70.0, -100.0, 20.0}, {0.12, -0.3, 0.25});
  const Synthetic s = synthetic(truth, 300, 0.6, 7);
  const auto h = ransacPnP(s.correspondences);
  ASSERT_TRUE(h);
  EXPECT_TRUE(h->translation_estimated);
  EXPECT_LT(rotationErrorDeg(h->T_camera_lidar, truth), 1e-6);
  EXPECT_LT((h->T_camera_lidar.translation() - truth.translation()).norm(), 1e-6);
  EXPECT_EQ(h->inliers, s.true_inliers);
}

TEST(PoseRansac, RotationOnlyIsExactForAPureRotation) {
  const Eigen::Isometry3d truth = pose({-30.0, 150.0, 45.0}, Eigen::Vector3d::Zero());
  const Synthetic s = synthetic(truth, 300, 0.8, 3);  // 80 % outliers: two-point samples still hit
  const auto h = ransacRotation(s.correspondences);
  ASSERT_TRUE(h);
  EXPECT_FALSE(h->translation_estimated);
  EXPECT_LT(rotationErrorDeg(h->T_camera_lidar, truth), 1e-6);
  EXPECT_EQ(h->inliers, s.true_inliers);
}

TEST(PoseRansac, RotationOnlyToleratesAShortBaselineAndRefinementAddsTheTranslation) {
  const Eigen::Isometry3d truth = pose({10.0, 95.0, -60.0}, {0.05, -0.08, 0.1});
  const Synthetic s = synthetic(truth, 300, 0.5, 11);
  PoseRansacOptions loose;
  loose.inlier_angle_deg = 2.0;  // covers the parallax of 14 cm at 5 m
  const auto rotation = ransacRotation(s.correspondences, loose);
  ASSERT_TRUE(rotation);
  EXPECT_LT(rotationErrorDeg(rotation->T_camera_lidar, truth), 0.5);
  const auto refined = refinePose(s.correspondences, rotation->T_camera_lidar);
  ASSERT_TRUE(refined);
  EXPECT_TRUE(refined->translation_estimated);
  EXPECT_LT(rotationErrorDeg(refined->T_camera_lidar, truth), 1e-6);
  EXPECT_LT((refined->T_camera_lidar.translation() - truth.translation()).norm(), 1e-6);
  EXPECT_EQ(refined->inliers, s.true_inliers);
}

TEST(PoseRansac, TooFewOrPureOutlierMatchesGiveNothing) {
  EXPECT_FALSE(ransacRotation({}));
  EXPECT_FALSE(ransacPnP({}));
  const Synthetic s = synthetic(pose({0, 90, 0}, {0, 0, 0}), 5, 0.0, 1);
  EXPECT_FALSE(ransacRotation(s.correspondences));  // below min_inliers
  EXPECT_FALSE(ransacPnP(s.correspondences));
  const Synthetic noise = synthetic(pose({0, 90, 0}, {0, 0, 0}), 200, 1.0, 5);
  EXPECT_FALSE(ransacRotation(noise.correspondences));
}
