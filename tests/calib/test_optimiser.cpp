#include <gtest/gtest.h>

#include <random>

#include "raves/calib/optimiser.hpp"

using namespace raves;

namespace {

// Line factors through the true projections of random points, with random line directions, plus outliers.
FactorSet syntheticFactors(const CameraModel& camera, const Eigen::Isometry3d& truth, int n, double outlier_fraction,
                           std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), px(0, 1);
  FactorSet set;
  while (int(set.size()) < n) {
    const Eigen::Vector3d p_camera(3 * u(rng), 2 * u(rng), 6 + 3 * u(rng));
    const auto pixel = camera.project(p_camera);
    if (!pixel || !camera.inImage(*pixel)) continue;
    const Eigen::Vector3d p_lidar = truth.inverse() * p_camera;
    Eigen::Vector2d q = *pixel;
    if (px(rng) < outlier_fraction) q += Eigen::Vector2d(40 * u(rng), 40 * u(rng));
    if (set.size() % 5 == 0) {
      set.points.push_back({p_lidar, q, FeatureKind::IntensityPoint});
    } else {
      const Eigen::Vector2d n_image = Eigen::Vector2d(u(rng), u(rng)).normalized();
      const Eigen::Vector2d along(-n_image.y(), n_image.x());
      set.lines.push_back({p_lidar, q + 30 * u(rng) * along, n_image, FeatureKind::DepthEdge});
    }
  }
  return set;
}

}  // namespace

class OptimiserConverges : public ::testing::TestWithParam<bool> {};

TEST_P(OptimiserConverges, FromSeveralDegreesWithOutliers) {
  const PinholeCamera camera(1280, 720, 900, 900, 640, 360, {-0.1, 0.02, 0, 0, 0});
  const Eigen::Isometry3d truth = expSE3((Vector6d() << 1.2, -1.1, 1.3, 0.1, -0.2, 0.05).finished());
  std::mt19937 rng(5);
  const FactorSet factors = syntheticFactors(camera, truth, 600, 0.1, rng);
  OptimiserOptions options;
  options.distribution_weights = GetParam();
  const Eigen::Isometry3d start = perturbLeft(truth, (Vector6d() << 0.03, -0.02, 0.04, 0.1, 0.05, -0.08).finished());
  const OptimisationResult r = optimise(factors, camera, start, options);
  const Eigen::Isometry3d error = r.T_camera_lidar * truth.inverse();
  EXPECT_LT(rotationAngleDeg(error.rotation()), 0.02);
  EXPECT_LT((r.T_camera_lidar.translation() - truth.translation()).norm(), 0.005);
  EXPECT_LT(r.final_cost, r.initial_cost);
  // Noise-free inliers: the estimated spread is tiny but positive.
  for (int i = 0; i < 6; ++i) EXPECT_GE(r.covariance(i, i), 0.0);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutDistributionWeights, OptimiserConverges, ::testing::Bool());

TEST(Optimiser, CovarianceGrowsAlongAnUnobservedDirection) {
  // Only horizontal image lines (normals along v): the rotation about the camera's x axis and the y translation
  // are observed; a set of lines in both directions observes everything better.
  const PinholeCamera camera(1280, 720, 900, 900, 640, 360);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  auto build = [&](bool both) {
    FactorSet set;
    for (int i = 0; i < 400; ++i) {
      const Eigen::Vector3d p(3 * u(rng), 2 * u(rng), 8);
      const Eigen::Vector2d px = *camera.project(p);
      const Eigen::Vector2d n = (both && i % 2) ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
      set.lines.push_back({p, px + Eigen::Vector2d(0.5 * u(rng), 0.5 * u(rng)), n, FeatureKind::DepthEdge});
    }
    return optimise(set, camera, Eigen::Isometry3d::Identity());
  };
  const auto one = build(false), two = build(true);
  EXPECT_GT(one.covariance(3, 3), 100 * two.covariance(3, 3));  // x translation: unobserved with one direction
}
