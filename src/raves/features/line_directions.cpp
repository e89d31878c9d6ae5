#include "raves/features/line_directions.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace raves {

namespace {

// Unit directions of one hemisphere, about `spacing_deg` apart (a Fibonacci lattice).
std::vector<Eigen::Vector3d> hemisphere(double spacing_deg) {
  const double step = spacing_deg * std::numbers::pi / 180.0;
  const int n = std::max(16, int(std::lround(2 * std::numbers::pi / (step * step))));
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}

}  // namespace

std::vector<LineDirection> dominantDirections(const std::vector<Eigen::Vector3d>& constraints,
                                              const std::vector<double>& weights, bool normals, int count,
                                              double tolerance_deg, double min_separation_deg) {
  // A direction v agrees with a line normal n when n.v is near 0, with a line direction d when |d.v| is near 1.
  const double tol = std::sin(tolerance_deg * std::numbers::pi / 180.0);
  auto agrees = [&](const Eigen::Vector3d& c, const Eigen::Vector3d& v) {
    const double dot = std::abs(c.dot(v));
    return normals ? dot < tol : std::sqrt(std::max(0.0, 1.0 - dot * dot)) < tol;
  };
  const std::vector<Eigen::Vector3d> lattice = hemisphere(0.5 * tolerance_deg);
  std::vector<double> support(lattice.size(), 0.0);
  for (std::size_t k = 0; k < lattice.size(); ++k)
    for (std::size_t i = 0; i < constraints.size(); ++i)
      if (agrees(constraints[i], lattice[k])) support[k] += weights[i];

  const double separation = std::cos(min_separation_deg * std::numbers::pi / 180.0);
  std::vector<LineDirection> found;
  std::vector<std::size_t> order(lattice.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return support[a] > support[b]; });
  for (const std::size_t k : order) {
    if (int(found.size()) >= count || support[k] <= 0) break;
    Eigen::Vector3d v = lattice[k];
    // Least squares over the agreeing lines: the direction most orthogonal to their normals, or most parallel
    // to their directions.
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < constraints.size(); ++i)
      if (agrees(constraints[i], v)) scatter += weights[i] * constraints[i] * constraints[i].transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
    v = eig.eigenvectors().col(normals ? 0 : 2);
    const bool distinct = std::none_of(found.begin(), found.end(),
                                       [&](const auto& f) { return std::abs(f.direction.dot(v)) > separation; });
    if (distinct) found.push_back({v, support[k]});
  }
  return found;
}

std::vector<LineDirection> vanishingDirections(const std::vector<LineSegment2D>& segments, const CameraModel& camera,
                                               int count) {
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> weights;
  for (const auto& s : segments) {
    const auto a = camera.unproject(s.a.cast<double>());
    const auto b = camera.unproject(s.b.cast<double>());
    if (!a || !b) continue;
    const Eigen::Vector3d n = a->cross(*b);
    if (n.norm() < 1e-6) continue;
    normals.push_back(n.normalized());
    weights.push_back(s.length());
  }
  return dominantDirections(normals, weights, true, count, 1.0);
}

std::vector<LineSegment2D> vanishingSegments(const ImageU8& image) {
  LineSegmentOptions options;
  options.min_length = std::max(20.0f, 0.03f * image.width);
  return detectLineSegments(image, options);
}

std::vector<LineDirection> edgeDirections(const std::vector<Eigen::Vector3f>& directions, int count) {
  std::vector<Eigen::Vector3d> unit;
  for (const auto& d : directions)
    if (d.squaredNorm() > 0.25f) unit.push_back(d.cast<double>().normalized());
  return dominantDirections(unit, std::vector<double>(unit.size(), 1.0), false, count, 3.0);
}

}  // namespace raves
