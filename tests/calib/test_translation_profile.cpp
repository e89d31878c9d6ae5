#include <gtest/gtest.h>

#include <random>

#include "raves/calib/translation_profile.hpp"

using namespace raves;

namespace {

// Exact matches of points spread over the image at depths in [near, far] (LiDAR frame = camera frame).
FactorSet matchesAt(const CameraModel& camera, double near, double far) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5), depth(near, far);
  FactorSet matches;
  for (int i = 0; i < 60; ++i) {
    const double z = depth(rng);
    const Eigen::Vector3d p(u(rng) * z, 0.75 * u(rng) * z, z);
    matches.points.push_back({p, *camera.project(p), FeatureKind::IntensityPoint, 0});
  }
  return matches;
}

}  // namespace

TEST(TranslationProfile, NearMatchesPinTheCameraCentre) {
  const PinholeCamera camera(640, 480, 500, 500, 319.5, 239.5);
  const Eigen::Vector3d slides =
      indistinguishableShifts(matchesAt(camera, 1.5, 4.0), camera, Eigen::Isometry3d::Identity(), 2.0);
  for (int axis = 0; axis < 3; ++axis) EXPECT_LE(slides[axis], 0.04) << "axis " << axis;
}

TEST(TranslationProfile, FarMatchesLetTheCameraCentreSlide) {
  const PinholeCamera camera(640, 480, 500, 500, 319.5, 239.5);
  // At 300 m a metre moves no match by a pixel once the rotation is re-fitted.
  const Eigen::Vector3d slides =
      indistinguishableShifts(matchesAt(camera, 300.0, 400.0), camera, Eigen::Isometry3d::Identity(), 2.0);
  for (int axis = 0; axis < 3; ++axis) EXPECT_GE(slides[axis], 0.5) << "axis " << axis;
}

TEST(TranslationProfile, NoMatchesDetermineNothing) {
  const PinholeCamera camera(640, 480, 500, 500, 319.5, 239.5);
  TranslationProfileOptions options;
  const Eigen::Vector3d slides =
      indistinguishableShifts(FactorSet{}, camera, Eigen::Isometry3d::Identity(), 2.0, options);
  EXPECT_EQ(slides, Eigen::Vector3d::Constant(options.max_shift_m));
}
