#include "raves/calib/distribution.hpp"

#include <Eigen/Eigenvalues>

namespace raves {

namespace {
// |F V| for a feature's normalised block F (rows x 3), reduced over the rows with the L1 norm.
Eigen::Vector3d projectedContribution(const Eigen::Matrix<double, 2, 3>& block, int rows, const Eigen::Matrix3d& V) {
  const double norm = block.topRows(rows).norm();  // vector norm for 1 row, Frobenius for 2
  if (norm < 1e-12) return Eigen::Vector3d::Zero();
  const Eigen::MatrixXd projected = (block.topRows(rows) / norm * V).cwiseAbs();
  return projected.colwise().sum().transpose();
}
}  // namespace

DistributionAnalysis analyseDistribution(const std::vector<Linearization>& features) {
  Matrix6d H = Matrix6d::Zero();
  for (const auto& f : features) H += f.jacobian.topRows(f.rows).transpose() * f.jacobian.topRows(f.rows);
  DistributionAnalysis out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> rr(H.topLeftCorner<3, 3>()), tt(H.bottomRightCorner<3, 3>());
  out.V_r = rr.eigenvectors();
  out.V_t = tt.eigenvectors();
  out.lambda_r = rr.eigenvalues();
  out.lambda_t = tt.eigenvalues();
  out.contributions.reserve(features.size());
  double sum = 0.0;
  for (const auto& f : features) {
    Eigen::Matrix<double, 6, 1> c;
    c.head<3>() = projectedContribution(f.jacobian.leftCols<3>(), f.rows, out.V_r);
    c.tail<3>() = projectedContribution(f.jacobian.rightCols<3>(), f.rows, out.V_t);
    out.contributions.push_back(c);
    sum += c.sum();
  }
  const double mean = features.empty() ? 1.0 : sum / features.size();
  out.weights.reserve(features.size());
  for (const auto& c : out.contributions) out.weights.push_back(mean > 0 ? c.sum() / mean : 1.0);
  return out;
}

}  // namespace raves
