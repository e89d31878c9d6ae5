#include "raves/calib/optimiser.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "raves/core/transform.hpp"

namespace raves {

namespace {

// The factors that project into the image, linearised, with their kind, pair and their index in the factor set
// (points first, then lines).
struct Linearized {
  std::vector<Linearization> rows;
  std::vector<FeatureKind> kinds;
  std::vector<int> pairs;
  std::vector<std::size_t> factor_index;
};

Linearized linearizeAll(const FactorSet& factors, const CameraModel& camera, const Eigen::Isometry3d& T) {
  Linearized out;
  out.rows.reserve(factors.size());
  std::size_t index = 0;
  auto add = [&](const auto& list) {
    for (const auto& f : list) {
      if (auto l = f.linearize(camera, T); l && camera.inImage(l->pixel)) {
        out.rows.push_back(*l);
        out.kinds.push_back(f.kind);
        out.pairs.push_back(f.pair);
        out.factor_index.push_back(index);
      }
      ++index;
    }
  };
  add(factors.points);
  add(factors.lines);
  return out;
}

double huberWeight(double r, double k) { return std::abs(r) <= k ? 1.0 : k / std::abs(r); }
double huberCost(double r, double k) { return std::abs(r) <= k ? 0.5 * r * r : k * (std::abs(r) - 0.5 * k); }

struct Normal {
  Matrix6d H = Matrix6d::Zero();
  Vector6d b = Vector6d::Zero();
  double cost = 0.0;
  double weighted_sq = 0.0, weight_sum = 0.0;
  int rows = 0;
};

// Normal equations with per-feature weights, the Huber kernel applied to each feature's residual norm.
Normal accumulate(const std::vector<Linearization>& lin, const std::vector<double>& weights, double huber) {
  Normal n;
  for (std::size_t i = 0; i < lin.size(); ++i) {
    const auto& l = lin[i];
    const double r = l.residual.head(l.rows).norm();
    const double w = weights[i] * huberWeight(r, huber);
    const auto J = l.jacobian.topRows(l.rows);
    n.H += w * J.transpose() * J;
    n.b += w * J.transpose() * l.residual.head(l.rows);
    n.cost += weights[i] * huberCost(r, huber);
    n.weighted_sq += w * r * r;
    n.weight_sum += w * l.rows;
    n.rows += l.rows;
  }
  return n;
}

// Cost of a candidate pose with the weights of the current linearisation point (features matched by index).
double costAt(const FactorSet& factors, const CameraModel& camera, const Eigen::Isometry3d& T,
              const std::vector<double>& weights_by_factor, double huber) {
  double cost = 0.0;
  std::size_t i = 0;
  auto add = [&](const auto& list) {
    for (const auto& f : list) {
      const double w = weights_by_factor[i++];
      if (w <= 0) continue;
      auto l = f.linearize(camera, T);
      // A factor leaving the image costs as much as a residual at the kernel's far tail.
      cost += w * (l && camera.inImage(l->pixel) ? huberCost(l->residual.head(l->rows).norm(), huber)
                                                  : huberCost(10 * huber, huber));
    }
  };
  add(factors.points);
  add(factors.lines);
  return cost;
}

// The inverse of a Hessian in which unobserved directions (eigenvalues near zero) keep a huge variance instead
// of the zero a pseudo-inverse would give them.
Matrix6d inverseKeepingUnobserved(const Matrix6d& H) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(H);
  const double floor = std::max(1e-300, 1e-12 * eig.eigenvalues().maxCoeff());
  const Vector6d inverse = eig.eigenvalues().cwiseMax(floor).cwiseInverse();
  return eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

OptimisationResult optimise(const FactorSet& factors, const CameraModel& camera, const Eigen::Isometry3d& initial,
                            const OptimiserOptions& options) {
  OptimisationResult result;
  Eigen::Isometry3d T = initial;
  double lambda = 1e-3;
  bool first = true;
  for (int it = 0; it < options.max_iterations; ++it) {
    // Re-linearise, recompute the distribution weights, and map them back to every factor for the cost test.
    const Linearized linearized = linearizeAll(factors, camera, T);
    const std::vector<Linearization>& lin = linearized.rows;
    if (lin.size() < 3) break;
    const std::vector<double> weights =
        options.distribution_weights ? analyseDistribution(lin).weights : std::vector<double>(lin.size(), 1.0);
    std::vector<double> by_factor(factors.size(), 0.0);
    for (std::size_t k = 0; k < lin.size(); ++k) by_factor[linearized.factor_index[k]] = weights[k];

    const Normal n = accumulate(lin, weights, options.huber_px);
    const double current = costAt(factors, camera, T, by_factor, options.huber_px);
    if (first) {
      result.initial_cost = current;
      first = false;
    }
    bool improved = false;
    Vector6d step = Vector6d::Zero();
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      Matrix6d A = n.H;
      A.diagonal() += lambda * n.H.diagonal().cwiseMax(1e-9);
      Eigen::Isometry3d candidate;
      if (options.rotation_only) {
        // Rotating about the camera centre: the translation part of the left perturbation follows the rotation.
        step.setZero();
        step.head<3>() = -A.topLeftCorner<3, 3>().ldlt().solve(n.b.head<3>());
        if (!step.allFinite()) break;
        const Eigen::Matrix3d dR = expSO3(step.head<3>());
        candidate = T;
        candidate.linear() = dR * T.linear();
        candidate.translation() = dR * T.translation();
      } else {
        step = -A.ldlt().solve(n.b);
        if (!step.allFinite()) break;
        candidate = perturbLeft(T, step);
      }
      if (costAt(factors, camera, candidate, by_factor, options.huber_px) < current) {
        T = candidate;
        lambda = std::max(lambda / 10, 1e-9);
        improved = true;
      } else {
        lambda *= 10;
      }
    }
    result.iterations = it + 1;
    if (!improved || step.norm() < options.step_tolerance) break;
  }

  // Final statistics at the solution.
  const Linearized final_lin = linearizeAll(factors, camera, T);
  result.T_camera_lidar = T;
  result.linearizations = final_lin.rows;
  result.kinds = final_lin.kinds;
  result.pairs = final_lin.pairs;
  result.active = final_lin.rows.size();
  if (!final_lin.rows.empty()) {
    result.analysis = analyseDistribution(final_lin.rows);
    const std::vector<double> weights =
        options.distribution_weights ? result.analysis.weights : std::vector<double>(final_lin.rows.size(), 1.0);
    const Normal n = accumulate(final_lin.rows, weights, options.huber_px);
    result.hessian = n.H;
    result.final_cost = n.cost;
    result.rms_px = n.weight_sum > 0 ? std::sqrt(n.weighted_sq / n.weight_sum) : 0.0;
    // Residual variance per unit weight, with the six degrees of freedom taken out.
    const double dof = std::max(1, n.rows - 6);
    const double sigma2 = n.weighted_sq / dof * (n.rows / std::max(1e-12, n.weight_sum));
    result.covariance = sigma2 * inverseKeepingUnobserved(n.H);
  }
  return result;
}

}  // namespace raves
