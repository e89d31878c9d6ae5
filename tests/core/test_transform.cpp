#include <gtest/gtest.h>

#include <random>

#include "raves/core/transform.hpp"

using namespace raves;

namespace {
Vector6d randomTwist(std::mt19937& rng, double scale) {
  std::normal_distribution<double> n(0.0, scale);
  Vector6d xi;
  for (int i = 0; i < 6; ++i) xi[i] = n(rng);
  return xi;
}
}  // namespace

TEST(Transform, ExpLogSO3RoundTrip) {
  std::mt19937 rng(1);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d w = randomTwist(rng, 1.0).head<3>();
    if (w.norm() > 3.1) continue;
    EXPECT_LT((logSO3(expSO3(w)) - w).norm(), 1e-9);
  }
  // Near pi the axis must survive too.
  const Eigen::Vector3d w = Eigen::Vector3d(1, 2, -1).normalized() * 3.14159;
  EXPECT_LT((logSO3(expSO3(w)) - w).norm(), 1e-6);
}

TEST(Transform, ExpLogSE3RoundTripAndMatchesMatrixExponentialSeries) {
  std::mt19937 rng(2);
  for (int i = 0; i < 100; ++i) {
    const Vector6d xi = randomTwist(rng, 0.8);
    const Eigen::Isometry3d T = expSE3(xi);
    EXPECT_LT((logSE3(T) - xi).norm(), 1e-9);
    // exp of the 4x4 twist matrix by its power series.
    Eigen::Matrix4d X = Eigen::Matrix4d::Zero();
    X.topLeftCorner<3, 3>() = hat(xi.head<3>());
    X.topRightCorner<3, 1>() = xi.tail<3>();
    Eigen::Matrix4d sum = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
    for (int k = 1; k < 40; ++k) {
      term = term * X / k;
      sum += term;
    }
    EXPECT_LT((T.matrix() - sum).norm(), 1e-9);
  }
}

TEST(Transform, LeftPerturbationFirstOrder) {
  // perturbLeft(T, d) p = p' + d_rot x p' + d_trans to first order, with p' = T p.
  const Eigen::Isometry3d T = expSE3((Vector6d() << 0.3, -0.2, 1.0, 0.5, -1.0, 2.0).finished());
  const Eigen::Vector3d p(1.0, 2.0, 3.0), q = T * p;
  Vector6d d;
  d << 1e-6, -2e-6, 3e-6, 4e-6, 5e-6, -6e-6;
  const Eigen::Vector3d expected = q + d.head<3>().cross(q) + d.tail<3>();
  EXPECT_LT((perturbLeft(T, d) * p - expected).norm(), 1e-10);
}

TEST(Transform, QuaternionOrders) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector4d xyzw = quaternionXYZW(R), wxyz = quaternionWXYZ(R);
  EXPECT_DOUBLE_EQ(xyzw[3], wxyz[0]);
  EXPECT_DOUBLE_EQ(xyzw[0], wxyz[1]);
  const Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  EXPECT_LT((q.toRotationMatrix() - R).norm(), 1e-12);
  EXPECT_NEAR(xyzw[3], std::cos(0.35), 1e-12);  // w = cos(angle / 2)
}

TEST(Transform, RollPitchYaw) {
  const Eigen::Vector3d rpy(0.1, -0.4, 2.5);
  const Eigen::Matrix3d R = fromRollPitchYaw(rpy);
  EXPECT_LT((rollPitchYaw(R) - rpy).norm(), 1e-12);
  // Pure yaw of 90 degrees sends x to y.
  EXPECT_LT((fromRollPitchYaw({0, 0, M_PI / 2}) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
}

TEST(Transform, FromMatrixOrthonormalises) {
  Eigen::Matrix4d M = expSE3((Vector6d() << 0.2, 0.1, -0.3, 1, 2, 3).finished()).matrix();
  M(0, 1) += 1e-4;  // a matrix printed with few digits
  const Eigen::Isometry3d T = fromMatrix(M);
  EXPECT_LT((T.rotation() * T.rotation().transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(T.rotation().determinant(), 1.0, 1e-12);
  EXPECT_LT((T.matrix() - M).norm(), 1e-3);
}

TEST(Transform, RotationAngleDeg) {
  EXPECT_NEAR(rotationAngleDeg(expSO3(Eigen::Vector3d(0, 0, 0.001 * kDegToRad))), 0.001, 1e-9);
  EXPECT_NEAR(rotationAngleDeg(expSO3(Eigen::Vector3d(1, 1, 0).normalized() * 120 * kDegToRad)), 120.0, 1e-9);
}
