#pragma once
// The paper's feature-distribution analysis (III-C): from every feature's Jacobian rows, the Hessian blocks
// H_rr and H_tt, their eigenvectors, and each feature's contribution along the six eigen-directions. The
// total contribution of a feature is its weight in the weighted least squares (the paper's Eq. 7).
#include <Eigen/Core>
#include <vector>

#include "raves/calib/factors.hpp"
#include "raves/core/transform.hpp"

namespace raves {

struct DistributionAnalysis {
  /// Eigenvectors of H_rr and H_tt (columns, eigenvalues ascending), and their eigenvalues.
  Eigen::Matrix3d V_r = Eigen::Matrix3d::Identity(), V_t = Eigen::Matrix3d::Identity();
  Eigen::Vector3d lambda_r = Eigen::Vector3d::Zero(), lambda_t = Eigen::Vector3d::Zero();
  /// Per feature: contributions along V_r's three directions, then V_t's (|F V| reduced by L1 over rows).
  std::vector<Eigen::Matrix<double, 6, 1>> contributions;
  /// Per feature: the sum of its six contributions, divided by the mean over features (mean weight 1).
  std::vector<double> weights;
};

/// Analyses the linearised features. A feature's rotation (translation) part J_r (J_t) is normalised by its
/// L2 norm — the vector norm for a 1-row line feature, the Frobenius norm for a 2-row point feature (the paper
/// says "L2 norm" without naming the matrix norm; Frobenius makes a point feature count like two lines) —
/// then projected on the eigenvectors.
DistributionAnalysis analyseDistribution(const std::vector<Linearization>& features);

}  // namespace raves
