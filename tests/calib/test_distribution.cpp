#include <gtest/gtest.h>

#include <random>

#include "raves/calib/distribution.hpp"

using namespace raves;

namespace {
Linearization lineRow(const Eigen::Matrix<double, 1, 6>& row) {
  Linearization l;
  l.rows = 1;
  l.jacobian.row(0) = row;
  return l;
}
}  // namespace

TEST(Distribution, FeaturesAlongOneDirectionContributeNothingOrthogonally) {
  // Every feature's rotation rows lie in the x-y plane and translation rows along x only: the z rotation and the
  // y and z translations are unobserved, so no feature contributes there.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Linearization> features;
  for (int i = 0; i < 100; ++i) {
    Eigen::Matrix<double, 1, 6> row;
    row << u(rng), u(rng), 0.0, 2 + u(rng), 0.0, 0.0;
    features.push_back(lineRow(row));
  }
  const DistributionAnalysis a = analyseDistribution(features);
  EXPECT_NEAR(a.lambda_r[0], 0.0, 1e-9);                          // smallest eigenvalue of H_rr
  EXPECT_NEAR(std::abs(a.V_r.col(0).z()), 1.0, 1e-9);            // ... along z
  EXPECT_NEAR(a.lambda_t[0], 0.0, 1e-9);
  EXPECT_NEAR(a.lambda_t[1], 0.0, 1e-9);
  for (const auto& c : a.contributions) {
    EXPECT_NEAR(c[0], 0.0, 1e-9);  // along the unobserved rotation
    EXPECT_NEAR(c[3], 0.0, 1e-9);  // and the two unobserved translations
    EXPECT_NEAR(c[4], 0.0, 1e-9);
    EXPECT_NEAR(c[5], 1.0, 1e-9);  // the observed translation takes all of the normalised row
  }
  double mean = 0;
  for (double w : a.weights) mean += w;
  EXPECT_NEAR(mean / a.weights.size(), 1.0, 1e-12);
}

TEST(Distribution, HandComputedContributions) {
  // Two line features with known rows; H_rr = diag(1 + 0.25, 4) for rotation rows (1,0,0) and (0.5, 2, 0).
  std::vector<Linearization> f{lineRow((Eigen::Matrix<double, 1, 6>() << 1, 0, 0, 0, 0, 3).finished()),
                               lineRow((Eigen::Matrix<double, 1, 6>() << 0.5, 2, 0, 0, 1, 0).finished())};
  const DistributionAnalysis a = analyseDistribution(f);
  // First feature's rotation part is a unit vector; its contributions are |components| in the eigenbasis, which
  // must have unit Euclidean norm and sum to the L1 norm of the rotated vector.
  const Eigen::Vector3d r0 = (a.V_r.transpose() * Eigen::Vector3d(1, 0, 0)).cwiseAbs();
  EXPECT_LT((a.contributions[0].head<3>() - r0).norm(), 1e-12);
  const Eigen::Vector3d t1 = (a.V_t.transpose() * Eigen::Vector3d(0, 1, 0)).cwiseAbs();
  EXPECT_LT((a.contributions[1].tail<3>() - t1).norm(), 1e-12);
  // A point feature's 2x3 block is normalised with the Frobenius norm and reduced with L1 over its rows.
  Linearization p;
  p.rows = 2;
  p.jacobian << 3, 0, 0, 1, 0, 0, 0, 4, 0, 0, 1, 0;
  const DistributionAnalysis b = analyseDistribution({p});
  const Eigen::Matrix<double, 2, 3> F = p.jacobian.leftCols<3>() / 5.0;
  const Eigen::Vector3d expected = (F * b.V_r).cwiseAbs().colwise().sum().transpose();
  EXPECT_LT((b.contributions[0].head<3>() - expected).norm(), 1e-12);
}
