#include "raves/eval/rectangle_fit.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace raves {

namespace {

double boundaryDistance(const Eigen::Vector2d& q, const Eigen::Vector2d& half) {
  const Eigen::Vector2d d = half - q.cwiseAbs();
  if (d.minCoeff() >= 0.0) return d.minCoeff();
  return d.cwiseMin(0.0).norm();
}

// The best rectangle whose first side runs along `angle`: its centre and size, and the cost.
FittedRectangle fitAtAngle(const std::vector<Eigen::Vector2d>& hull, double angle,
                           const std::optional<Eigen::Vector2d>& size) {
  const Eigen::Vector2d a(std::cos(angle), std::sin(angle)), b(-a.y(), a.x());
  std::vector<Eigen::Vector2d> local;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  for (const auto& p : hull) {
    local.emplace_back(a.dot(p), b.dot(p));
    lo = lo.cwiseMin(local.back());
    hi = hi.cwiseMax(local.back());
  }
  Eigen::Vector2d centre = 0.5 * (lo + hi);
  const Eigen::Vector2d half = size ? Eigen::Vector2d(0.5 * *size) : Eigen::Vector2d(0.5 * (hi - lo));
  if (size) {
    // Alternate: give each vertex its nearest side, then move the centre so those sides pass through them.
    for (int iteration = 0; iteration < 10; ++iteration) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero(), count = Eigen::Vector2d::Zero();
      for (const auto& q : local) {
        const Eigen::Vector2d r = q - centre;
        const Eigen::Vector2d gap = half - r.cwiseAbs();
        const int k = std::abs(gap.x()) < std::abs(gap.y()) ? 0 : 1;
        sum[k] += q[k] - std::copysign(half[k], r[k]);
        count[k] += 1.0;
      }
      for (int k = 0; k < 2; ++k)
        if (count[k] > 0) centre[k] = sum[k] / count[k];
    }
  }
  double cost = 0.0;
  for (const auto& q : local) cost += std::pow(boundaryDistance(q - centre, half), 2);
  FittedRectangle r;
  r.centre = centre.x() * a + centre.y() * b;
  r.axis = a;
  r.size = 2.0 * half;
  r.rms = std::sqrt(cost / double(local.size()));
  return r;
}

}  // namespace

std::optional<FittedRectangle> fitRectangle(const std::vector<Eigen::Vector2d>& points,
                                            const std::optional<Eigen::Vector2d>& size) {
  if (points.size() < 3) return std::nullopt;
  std::vector<cv::Point2f> cv_points, cv_hull;
  for (const auto& p : points) cv_points.emplace_back(float(p.x()), float(p.y()));
  cv::convexHull(cv_points, cv_hull);
  if (cv_hull.size() < 3) return std::nullopt;
  std::vector<Eigen::Vector2d> hull;
  for (const auto& p : cv_hull) hull.emplace_back(p.x, p.y);

  // Coarse search over every orientation (half a turn covers a rectangle), then a fine one around the best.
  const double deg = std::numbers::pi / 180.0;
  FittedRectangle best = fitAtAngle(hull, 0.0, size);
  for (double angle = deg; angle < 180.0 * deg; angle += deg) {
    const FittedRectangle r = fitAtAngle(hull, angle, size);
    if (r.rms < best.rms) best = r;
  }
  const double coarse = std::atan2(best.axis.y(), best.axis.x());
  for (double angle = coarse - deg; angle <= coarse + deg; angle += 0.02 * deg) {
    const FittedRectangle r = fitAtAngle(hull, angle, size);
    if (r.rms < best.rms) best = r;
  }
  return best;
}

}  // namespace raves
