#include <gtest/gtest.h>

#include <random>

#include "raves/calib/factors.hpp"
#include "raves/core/transform.hpp"

using namespace raves;

namespace {

const Eigen::Isometry3d kPose = expSE3((Vector6d() << 0.1, -0.2, 0.05, 0.3, -0.1, 0.2).finished());

// d(residual)/d(delta) by central differences of the left perturbation.
template <typename Factor>
Eigen::MatrixXd numericJacobian(const Factor& factor, const CameraModel& camera, int rows) {
  Eigen::MatrixXd J(rows, 6);
  for (int k = 0; k < 6; ++k) {
    Vector6d d = Vector6d::Zero();
    d[k] = 1e-6;
    const auto plus = factor.linearize(camera, perturbLeft(kPose, d));
    const auto minus = factor.linearize(camera, perturbLeft(kPose, -d));
    J.col(k) = (plus->residual.head(rows) - minus->residual.head(rows)) / 2e-6;
  }
  return J;
}

std::vector<std::unique_ptr<CameraModel>> cameras() {
  std::vector<std::unique_ptr<CameraModel>> out;
  out.push_back(std::make_unique<PinholeCamera>(1280, 720, 900, 900, 640, 360, std::vector<double>{-0.2, 0.05, 1e-3, -1e-3, 0.01}));
  out.push_back(std::make_unique<FisheyeCamera>(1280, 1280, 400, 400, 640, 640, std::vector<double>{0.03, -0.01, 0.002, 0}));
  out.push_back(std::make_unique<EquirectangularCamera>(2048, 1024));
  return out;
}

}  // namespace

TEST(Factors, PointAndLineJacobiansMatchFiniteDifferencesForEveryCameraModel) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto& camera : cameras()) {
    int tested = 0;
    while (tested < 50) {
      const Eigen::Vector3d p_camera(2 * u(rng), 2 * u(rng), 4 + 2 * u(rng));
      const Eigen::Vector3d p_lidar = kPose.inverse() * p_camera;
      const PointFactor point{p_lidar, Eigen::Vector2d(600, 300)};
      const LineFactor line{p_lidar, Eigen::Vector2d(600, 300), Eigen::Vector2d(u(rng), u(rng)).normalized()};
      const auto lp = point.linearize(*camera, kPose);
      const auto ll = line.linearize(*camera, kPose);
      ASSERT_TRUE(lp && ll);
      ++tested;
      const Eigen::MatrixXd Jp = numericJacobian(point, *camera, 2), Jl = numericJacobian(line, *camera, 1);
      EXPECT_LT((lp->jacobian - Jp).norm(), 1e-3 * std::max(1.0, Jp.norm())) << camera->name();
      EXPECT_LT((ll->jacobian.topRows(1) - Jl).norm(), 1e-3 * std::max(1.0, Jl.norm())) << camera->name();
    }
  }
}

TEST(Factors, PinholeJacobianHasTheClosedForm) {
  // METHOD.md's corrected form for an undistorted pinhole, at the camera-frame point.
  const PinholeCamera camera(1000, 1000, 800, 700, 500, 500);
  const Eigen::Vector3d Pc(0.5, -0.3, 4.0);
  const PointFactor f{Pc, Eigen::Vector2d::Zero()};
  const auto l = f.linearize(camera, Eigen::Isometry3d::Identity());
  const double X = Pc.x(), Y = Pc.y(), Z = Pc.z(), fx = 800, fy = 700;
  Matrix26d expected;
  expected << -fx * X * Y / (Z * Z), fx + fx * X * X / (Z * Z), -fx * Y / Z, fx / Z, 0, -fx * X / (Z * Z),
      -fy - fy * Y * Y / (Z * Z), fy * X * Y / (Z * Z), fy * X / Z, 0, fy / Z, -fy * Y / (Z * Z);
  EXPECT_LT((l->jacobian - expected).norm(), 1e-9);
}

TEST(Factors, LineResidualIsSignedDistanceToTheLine) {
  const PinholeCamera camera(1000, 1000, 800, 800, 500, 500);
  const LineFactor f{Eigen::Vector3d(0, 0, 5), Eigen::Vector2d(497, 100), Eigen::Vector2d(1, 0)};
  EXPECT_NEAR(f.linearize(camera, Eigen::Isometry3d::Identity())->residual[0], 3.0, 1e-12);
  EXPECT_FALSE(f.linearize(camera, expSE3((Vector6d() << 0, 0, 0, 0, 0, -10).finished())));  // behind
}
