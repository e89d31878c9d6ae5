#include "raves/features/sensor_origin.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace raves {

namespace {

struct RingPoint {
  Eigen::Vector3d p;
  int ring;
};

// Tangent of each point's elevation seen from `apex` less its ring's mean (the cone through the ring), with
// the derivatives of that difference by the apex; points nearer than the minimum range are left out.
struct ConeResiduals {
  std::vector<double> e;
  std::vector<Eigen::Vector3d> J;
  double rms = 0.0;
};

ConeResiduals coneResiduals(const std::vector<RingPoint>& points, int rings, const Eigen::Vector3d& apex,
                            double min_range) {
  std::vector<double> a(points.size(), 0.0);
  std::vector<Eigen::Vector3d> da(points.size(), Eigen::Vector3d::Zero());
  std::vector<bool> used(points.size(), false);
  std::vector<double> sum(rings, 0.0), count(rings, 0.0);
  std::vector<Eigen::Vector3d> dsum(rings, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d d = points[i].p - apex;
    const double horizontal = std::hypot(d.x(), d.y());
    if (horizontal < min_range) continue;
    used[i] = true;
    a[i] = d.z() / horizontal;
    // d a / d apex: z falls as the apex rises; the horizontal distance changes as it moves sideways.
    const double h3 = horizontal * horizontal * horizontal;
    da[i] = Eigen::Vector3d(d.z() * d.x() / h3, d.z() * d.y() / h3, -1.0 / horizontal);
    sum[points[i].ring] += a[i];
    dsum[points[i].ring] += da[i];
    count[points[i].ring] += 1.0;
  }
  ConeResiduals r;
  double squares = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int k = points[i].ring;
    if (!used[i] || count[k] < 2) continue;
    r.e.push_back(a[i] - sum[k] / count[k]);
    r.J.push_back(da[i] - dsum[k] / count[k]);
    squares += r.e.back() * r.e.back();
  }
  r.rms = r.e.empty() ? 0.0 : std::atan(std::sqrt(squares / r.e.size())) * 180.0 / std::numbers::pi;
  return r;
}

// Gauss-Newton on the apex alone, each ring's cone slope eliminated (its mean), the step halved while it does
// not lower the scatter. Returns the apex and its scatter (degrees).
std::pair<Eigen::Vector3d, double> refineApex(const std::vector<RingPoint>& points, int rings, Eigen::Vector3d apex,
                                              const SensorOriginOptions& options) {
  ConeResiduals r = coneResiduals(points, rings, apex, options.min_range_m);
  if (r.e.size() < 100) return {apex, std::numeric_limits<double>::infinity()};
  for (int iteration = 0; iteration < 30; ++iteration) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < r.e.size(); ++i) {
      H += r.J[i] * r.J[i].transpose();
      g += r.J[i] * r.e[i];
    }
    Eigen::Vector3d step = -H.ldlt().solve(g);
    if (!step.allFinite()) break;
    bool improved = false;
    for (int halving = 0; halving < 8 && !improved; ++halving, step /= 2) {
      if ((apex + step).norm() > options.max_offset_m) continue;
      ConeResiduals next = coneResiduals(points, rings, apex + step, options.min_range_m);
      if (next.e.size() >= 100 && next.rms < r.rms) {
        apex += step;
        r = std::move(next);
        improved = true;
      }
    }
    if (!improved || step.norm() < 1e-4) break;
  }
  return {apex, r.rms};
}

// Runs of the scan order along which the azimuth seen from the origin advances steadily: each lies within one
// ring (a sweep stored ring by ring, as KITTI's, turns back at every ring's end). Seen from the wrong viewpoint
// near points may turn back too, which only splits a ring; the rings' elevations, by contrast, would be those
// seen from the origin (which is why they are not clustered here).
std::vector<std::uint16_t> scanRuns(const PointCloud& cloud) {
  std::vector<std::uint16_t> run(cloud.size(), 0);
  int current = 0;
  double previous = 0.0, travelled = 0.0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    const double azimuth = std::atan2(double(p.y()), double(p.x())) * 180.0 / std::numbers::pi;
    double step = azimuth - previous;
    if (step > 180.0) step -= 360.0;
    if (step <= -180.0) step += 360.0;
    travelled += std::abs(step);
    // A jump, or a full turn: the next ring may start where this one ended.
    if (i > 0 && (std::abs(step) > 2.0 || travelled > 350.0)) {
      current = std::min(current + 1, 65535);
      travelled = 0.0;
    }
    run[i] = std::uint16_t(current);
    previous = azimuth;
  }
  return run;
}

}  // namespace

std::optional<SensorOrigin> fitSpinningOrigin(const PointCloud& cloud, const SensorOriginOptions& options) {
  if (cloud.size() < 1000) return std::nullopt;
  const std::vector<std::uint16_t> ring = cloud.hasRing() ? cloud.ring : scanRuns(cloud);
  const std::size_t stride = std::max<std::size_t>(1, cloud.size() / options.max_points);
  std::vector<RingPoint> points;
  int rings = 0;
  for (std::size_t i = 0; i < cloud.size(); i += stride) {
    if (!cloud.points[i].allFinite()) continue;
    points.push_back({cloud.points[i].cast<double>(), ring[i]});
    rings = std::max(rings, int(ring[i]) + 1);
  }
  const ConeResiduals at_origin = coneResiduals(points, rings, Eigen::Vector3d::Zero(), options.min_range_m);
  if (at_origin.e.size() < 100) return std::nullopt;
  // Gauss-Newton converges from a metre or so away along one axis but not always from farther along two (a
  // nuScenes sweep moved 0.9 m forward and 1.8 m up): it starts from the origin and from the best apex of a
  // coarse grid, scored on a twentieth of the points.
  std::vector<RingPoint> sparse;
  for (std::size_t i = 0; i < points.size(); i += 20) sparse.push_back(points[i]);
  Eigen::Vector3d grid_best = Eigen::Vector3d::Zero();
  double grid_rms = std::numeric_limits<double>::infinity();
  constexpr double kGridStep = 0.75;
  const int reach = int(options.grid_radius_m / kGridStep);
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -reach; k <= reach; ++k) {
        const Eigen::Vector3d apex = kGridStep * Eigen::Vector3d(i, j, k);
        const ConeResiduals r = coneResiduals(sparse, rings, apex, options.min_range_m);
        if (r.e.size() >= 50 && r.rms < grid_rms) grid_rms = r.rms, grid_best = apex;
      }
  std::optional<SensorOrigin> best;
  for (const Eigen::Vector3d& start : {Eigen::Vector3d(Eigen::Vector3d::Zero()), grid_best}) {
    const auto [apex, rms] = refineApex(points, rings, start, options);
    if (!best || rms < best->scatter_deg) best = SensorOrigin{apex, rms, at_origin.rms};
  }
  return best;
}

std::optional<Eigen::Vector3d> offsetSpinningOrigin(const PointCloud& cloud, const SensorOriginOptions& options) {
  const auto fit = fitSpinningOrigin(cloud, options);
  if (!fit || fit->position.norm() < options.min_offset_m || fit->scatter_deg > options.max_scatter_deg ||
      fit->scatter_deg > options.max_scatter_ratio * fit->scatter_at_origin_deg)
    return std::nullopt;
  return fit->position;
}

}  // namespace raves
