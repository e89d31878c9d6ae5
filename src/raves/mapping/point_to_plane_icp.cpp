#include "raves/mapping/point_to_plane_icp.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "raves/core/transform.hpp"

namespace raves::mapping {
namespace {

struct NormalEquations {
  Matrix6d H = Matrix6d::Zero();
  Vector6d g = Vector6d::Zero();
  double squared = 0;
  std::size_t count = 0;
  void add(const NormalEquations& o) {
    H += o.H, g += o.g, squared += o.squared, count += o.count;
  }
};

// Residual n . (T p - q) with the left perturbation T <- exp(d) T: d r / d d = [(T p) x n, n].
NormalEquations linearise(const std::vector<Eigen::Vector3f>& source, const PlaneMap& target, const Eigen::Isometry3d& T,
                          float max_distance, double scale) {
  const Eigen::Isometry3f Tf = T.cast<float>();
  // Deterministic: the same sums in the same order however the threads are scheduled, so a map does not depend
  // on the machine's load.
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, source.size(), 1024), NormalEquations{},
      [&](const tbb::blocked_range<std::size_t>& r, NormalEquations acc) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const Eigen::Vector3f p = Tf * source[i];
          const auto plane = target.nearestPlane(p, max_distance);
          if (!plane) continue;
          const Eigen::Vector3d n = plane->normal.cast<double>(), pd = p.cast<double>();
          const double residual = n.dot(pd - plane->point.cast<double>());
          Vector6d J;
          J << pd.cross(n), n;
          const double u = residual / scale, w = 1.0 / ((1 + u * u) * (1 + u * u));  // Geman-McClure
          acc.H.noalias() += w * J * J.transpose();
          acc.g.noalias() += w * residual * J;
          acc.squared += residual * residual;
          ++acc.count;
        }
        return acc;
      },
      [](NormalEquations a, const NormalEquations& b) {
        a.add(b);
        return a;
      });
}

}  // namespace

IcpResult alignPointToPlane(const std::vector<Eigen::Vector3f>& source, const PlaneMap& target,
                            const Eigen::Isometry3d& initial, const IcpOptions& options) {
  IcpResult result;
  result.T_target_source = initial;
  constexpr std::size_t kMinCorrespondences = 30;
  for (const float max_distance : options.max_distances_m) {
    const double scale = std::max(options.robust_scale_m, options.robust_scale_fraction * max_distance);
    for (int it = 0; it < options.max_iterations; ++it) {
      const NormalEquations eq = linearise(source, target, result.T_target_source, max_distance, scale);
      result.correspondences = eq.count;
      result.rms_m = eq.count ? std::sqrt(eq.squared / double(eq.count)) : 0.0;
      ++result.iterations;
      if (eq.count < kMinCorrespondences) return result;
      // A little damping keeps directions the planes do not constrain (a corridor's axis) from running off.
      const Matrix6d H = eq.H + 1e-6 * eq.H.trace() * Matrix6d::Identity();
      const Vector6d step = -H.ldlt().solve(eq.g);
      result.T_target_source = perturbLeft(result.T_target_source, step);
      if (step.norm() < options.converged_step) break;
    }
  }
  result.ok = result.correspondences >= kMinCorrespondences;
  return result;
}

}  // namespace raves::mapping
