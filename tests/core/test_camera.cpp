#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "raves/core/camera.hpp"

using namespace raves;

namespace {

std::vector<Eigen::Vector3d> randomPointsInView(std::mt19937& rng, double max_tan, int n) {
  std::uniform_real_distribution<double> t(-max_tan, max_tan), z(0.5, 30.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    const double depth = z(rng);
    points.emplace_back(t(rng) * depth, t(rng) * depth, depth);
  }
  return points;
}

// Central differences of the projection against the analytic Jacobian.
void expectJacobianMatchesFiniteDifferences(const CameraModel& camera, const Eigen::Vector3d& p) {
  Matrix23d J;
  ASSERT_TRUE(camera.project(p, &J));
  Matrix23d numeric;
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(p[k]));
    Eigen::Vector3d a = p, b = p;
    a[k] += h;
    b[k] -= h;
    const auto pa = camera.project(a), pb = camera.project(b);
    ASSERT_TRUE(pa && pb);
    numeric.col(k) = (*pa - *pb) / (2 * h);
  }
  EXPECT_LT((J - numeric).norm(), 1e-4 * std::max(1.0, numeric.norm())) << camera.name() << " at " << p.transpose();
}

}  // namespace

class PinholeDistortion : public ::testing::TestWithParam<std::vector<double>> {};

TEST_P(PinholeDistortion, MatchesOpenCvProjectPoints) {
  const PinholeCamera camera(1280, 720, 900.0, 905.0, 640.3, 362.1, GetParam());
  std::mt19937 rng(7);
  const auto points = randomPointsInView(rng, 0.6, 500);
  std::vector<cv::Point3d> object;
  for (const auto& p : points) object.emplace_back(p.x(), p.y(), p.z());
  cv::Mat K = (cv::Mat_<double>(3, 3) << 900.0, 0, 640.3, 0, 905.0, 362.1, 0, 0, 1);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, GetParam(), expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto px = camera.project(points[i]);
    ASSERT_TRUE(px) << points[i].transpose();
    EXPECT_NEAR(px->x(), expected[i].x, 1e-6);
    EXPECT_NEAR(px->y(), expected[i].y, 1e-6);
  }
}

TEST_P(PinholeDistortion, JacobianAndUnprojection) {
  const PinholeCamera camera(1280, 720, 900.0, 905.0, 640.3, 362.1, GetParam());
  std::mt19937 rng(8);
  for (const auto& p : randomPointsInView(rng, 0.6, 200)) {
    expectJacobianMatchesFiniteDifferences(camera, p);
    const auto bearing = camera.unproject(*camera.project(p));
    ASSERT_TRUE(bearing);
    EXPECT_LT((*bearing - p.normalized()).norm(), 1e-7);
  }
}

INSTANTIATE_TEST_SUITE_P(OpenCvForms, PinholeDistortion,
                         ::testing::Values(std::vector<double>{}, std::vector<double>{0, 0, 0, 0, 0},
                                           std::vector<double>{-0.28, 0.07, 0.001, -0.0005},
                                           std::vector<double>{-0.3, 0.1, 0.0008, 0.0004, -0.015},
                                           std::vector<double>{0.2, -0.05, 0.001, 0.0007, 0.01, 0.5, -0.02, 0.03}));

TEST(PinholeCamera, RejectsPointsBeyondTheFoldOfTheDistortion) {
  // Strong barrel distortion turns back at some radius; a point beyond it must not project.
  const PinholeCamera camera(1280, 720, 600, 600, 640, 360, {-0.4, 0.0, 0, 0, 0});  // r - 0.4 r^3 turns at r = 0.913
  EXPECT_NEAR(camera.maxValidRadius(), 0.9129, 2e-3);
  const double r = camera.maxValidRadius() + 0.1;
  EXPECT_FALSE(camera.project({r, 0.0, 1.0}));
  EXPECT_TRUE(camera.project({0.5 * camera.maxValidRadius(), 0.0, 1.0}));
  EXPECT_FALSE(camera.project({0.0, 0.0, -1.0}));
}

TEST(PinholeCamera, RejectsWrongCoefficientCount) {
  EXPECT_THROW(PinholeCamera(10, 10, 1, 1, 5, 5, {0.1, 0.2, 0.3}), std::invalid_argument);
}

TEST(PinholeCamera, ScaledKeepsPixelCentres) {
  const PinholeCamera camera(1000, 500, 800, 800, 499.5, 249.5);
  const auto half = camera.scaled(0.5);
  const Eigen::Vector3d p(0.3, -0.1, 2.0);
  const Eigen::Vector2d full = *camera.project(p), small = *half->project(p);
  EXPECT_NEAR(small.x(), (full.x() + 0.5) * 0.5 - 0.5, 1e-9);
  EXPECT_EQ(half->width(), 500);
}

TEST(FisheyeCamera, MatchesOpenCvFisheyeProjectPoints) {
  const std::vector<double> k{0.05, -0.01, 0.002, -0.0003};
  const FisheyeCamera camera(1920, 1080, 500.0, 501.0, 960.5, 540.2, k);
  std::mt19937 rng(9);
  const auto points = randomPointsInView(rng, 2.5, 500);  // up to about 74 degrees off-axis
  std::vector<cv::Point3d> object;
  for (const auto& p : points) object.emplace_back(p.x(), p.y(), p.z());
  cv::Mat K = (cv::Mat_<double>(3, 3) << 500.0, 0, 960.5, 0, 501.0, 540.2, 0, 0, 1);
  std::vector<cv::Point2d> expected;
  cv::fisheye::projectPoints(object, expected, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, k);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto px = camera.project(points[i]);
    ASSERT_TRUE(px);
    EXPECT_NEAR(px->x(), expected[i].x, 1e-6);
    EXPECT_NEAR(px->y(), expected[i].y, 1e-6);
  }
}

TEST(FisheyeCamera, JacobianAndUnprojectionBeyondNinetyDegrees) {
  const FisheyeCamera camera(1920, 1080, 400.0, 400.0, 960, 540, {0.02, -0.003, 0.0004, -0.00002});
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tested = 0;
  while (tested < 300) {
    const Eigen::Vector3d p = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 5.0;
    const double theta = std::atan2(p.head<2>().norm(), p.z());
    if (theta > 1.65 || p.norm() < 0.1) continue;  // a 190-degree lens
    ++tested;
    expectJacobianMatchesFiniteDifferences(camera, p);
    const auto bearing = camera.unproject(*camera.project(p));
    ASSERT_TRUE(bearing);
    EXPECT_LT((*bearing - p.normalized()).norm(), 1e-7);
  }
  EXPECT_TRUE(camera.project({1.0, 0.0, -0.05}));  // just behind the image plane, still in view
}

TEST(EquirectangularCamera, CoversTheSphereWithJacobian) {
  const EquirectangularCamera camera(2048, 1024);
  // Forward is the image centre, right is three quarters across, up (-y) is the top.
  EXPECT_LT((*camera.project({0, 0, 1}) - Eigen::Vector2d(1023.5, 511.5)).norm(), 1e-9);
  EXPECT_LT((*camera.project({1, 0, 0}) - Eigen::Vector2d(1535.5, 511.5)).norm(), 1e-9);
  EXPECT_LT(camera.project({0, -1, 0.001})->y(), 1.0);
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 3);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p(n(rng), n(rng), n(rng));
    if (std::hypot(p.x(), p.z()) < 0.2) continue;
    expectJacobianMatchesFiniteDifferences(camera, p);
    EXPECT_LT((*camera.unproject(*camera.project(p)) - p.normalized()).norm(), 1e-9);
  }
}
