#include <gtest/gtest.h>

#include "raves/core/transform.hpp"
#include "raves/eval/pose_error.hpp"

using namespace raves;

TEST(PoseError, ReproducesAHandMadeOffset) {
  const Eigen::Isometry3d truth = expSE3((Vector6d() << 1.2, -0.4, 2.0, 0.1, -0.3, 0.05).finished());
  Eigen::Isometry3d estimate = truth;
  estimate.linear() = Eigen::AngleAxisd(2.0 * kDegToRad, Eigen::Vector3d::UnitZ()) * truth.rotation();
  estimate.translation() += Eigen::Vector3d(0.03, 0.0, -0.04);
  const PoseError e = poseError(estimate, truth);
  EXPECT_NEAR(e.rotation_deg, 2.0, 1e-9);
  EXPECT_NEAR(e.rotation_rpy_deg.z(), 2.0, 1e-9);  // a pure yaw about the camera's z axis
  EXPECT_NEAR(e.rotation_rpy_deg.x(), 0.0, 1e-9);
  EXPECT_NEAR(e.translation_m, 0.05, 1e-12);
  EXPECT_NEAR(e.translation_xyz_m.z(), -0.04, 1e-12);
}
