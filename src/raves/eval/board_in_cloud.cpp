#include "raves/eval/board_in_cloud.hpp"

#include <Eigen/Eigenvalues>
#include <random>

#include "raves/eval/rectangle_fit.hpp"

namespace raves {

namespace {

constexpr double kPlaneDistance = 0.03;  // m: range noise of spinning LiDARs is 1-3 cm
constexpr int kRansacIterations = 300;

struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitZ();
  double distance(const Eigen::Vector3d& p) const { return std::abs(normal.dot(p - point)); }
};

Eigen::Vector3d at(const PointCloud& cloud, std::size_t i) { return cloud.points[i].cast<double>(); }

// Least-squares plane and its in-plane axes (largest spread first).
Plane fitPlane(const PointCloud& cloud, const std::vector<std::size_t>& idx, Eigen::Matrix3d* axes = nullptr) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (auto i : idx) mean += at(cloud, i);
  mean /= double(idx.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (auto i : idx) cov += (at(cloud, i) - mean) * (at(cloud, i) - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (axes) *axes = eig.eigenvectors();
  return {mean, eig.eigenvectors().col(0)};
}

std::vector<std::size_t> ransacInliers(const PointCloud& cloud, const std::vector<std::size_t>& seeds) {
  std::mt19937_64 rng(0xb0a2d);
  std::uniform_int_distribution<std::size_t> pick(0, seeds.size() - 1);
  std::vector<std::size_t> best;
  for (int it = 0; it < kRansacIterations; ++it) {
    const Eigen::Vector3d a = at(cloud, seeds[pick(rng)]), b = at(cloud, seeds[pick(rng)]), c = at(cloud, seeds[pick(rng)]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    const Plane plane{a, n.normalized()};
    std::vector<std::size_t> inliers;
    for (auto i : seeds)
      if (plane.distance(at(cloud, i)) < kPlaneDistance) inliers.push_back(i);
    if (inliers.size() > best.size()) best = std::move(inliers);
  }
  return best;
}

// Drops points of thin in-plane appendages (the board's stand, a holder's arm): their neighbourhood within
// `radius` is a strip, where the board's, even at its corners and between sparse scan lines, is a disc sector.
std::vector<std::size_t> withoutAppendages(const std::vector<Eigen::Vector2d>& points, double radius) {
  constexpr double kMinWidth = 0.03;  // m: smallest second-axis spread of a board neighbourhood
  constexpr std::size_t kMaxReference = 4000;  // neighbours are counted on a subsample of dense boards
  const std::size_t stride = std::max<std::size_t>(1, points.size() / kMaxReference);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
    int n = 0;
    for (std::size_t j = 0; j < points.size(); j += stride) {
      const Eigen::Vector2d d = points[j] - points[i];
      if (d.squaredNorm() > radius * radius) continue;
      mean += d;
      second += d * d.transpose();
      ++n;
    }
    if (n < 3) continue;
    mean /= n;
    const Eigen::Matrix2d cov = second / n - mean * mean.transpose();
    if (std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvalues()[0])) >= kMinWidth)
      kept.push_back(i);
  }
  return kept;
}

}  // namespace

std::optional<BoardInCloud> findBoardInCloud(const PointCloud& cloud, const std::vector<std::size_t>& seeds,
                                             const CheckerboardSpec& spec) {
  if (seeds.size() < 10) return std::nullopt;
  const std::vector<std::size_t> seed_inliers = ransacInliers(cloud, seeds);
  if (seed_inliers.size() < 10) return std::nullopt;
  const Plane seed_plane = fitPlane(cloud, seed_inliers);

  // The whole board: every point of the cloud on the plane within the board's reach of the seed centre (the
  // seeds may miss its rim).
  const Eigen::Vector2d nominal =
      spec.board_size_m.value_or(Eigen::Vector2d((spec.cols + 3) * spec.square_m, (spec.rows + 3) * spec.square_m));
  const double reach = 0.6 * nominal.norm();
  std::vector<std::size_t> board;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = at(cloud, i);
    if (seed_plane.distance(p) < kPlaneDistance && (p - seed_plane.point).norm() < reach) board.push_back(i);
  }
  Eigen::Matrix3d axes;
  const Plane plane = fitPlane(cloud, board, &axes);
  const Eigen::Vector3d u = axes.col(2), v = axes.col(1);
  std::vector<Eigen::Vector2d> in_plane;
  double square_sum = 0.0;
  for (auto i : board) {
    const Eigen::Vector3d d = at(cloud, i) - plane.point;
    in_plane.emplace_back(u.dot(d), v.dot(d));
    square_sum += std::pow(plane.normal.dot(d), 2);
  }
  std::vector<Eigen::Vector2d> body;
  for (auto k : withoutAppendages(in_plane, 0.25 * nominal.minCoeff())) body.push_back(in_plane[k]);
  const auto outline = fitRectangle(body, spec.board_size_m);
  if (!outline) return std::nullopt;
  // Reject planes that are no board: a wall or the floor fills far more than the board's outline.
  const auto sorted = [](const Eigen::Vector2d& s) { return Eigen::Vector2d(s.maxCoeff(), s.minCoeff()); };
  if (!spec.board_size_m && (sorted(outline->size).array() > 1.3 * sorted(nominal).array()).any()) return std::nullopt;

  // The pattern's longer dimension runs along the outline's longer side.
  Eigen::Vector2d along = outline->axis, across(-along.y(), along.x());
  Eigen::Vector2d size = outline->size;
  if ((size.x() < size.y()) != (spec.cols < spec.rows)) {
    std::swap(along, across);
    std::swap(size.x(), size.y());
  }
  BoardInCloud result;
  const auto lift = [&](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x() * u + q.y() * v); };
  result.centre = plane.point + lift(outline->centre);
  result.normal = plane.normal;
  result.size = size;
  result.points = board.size();
  result.plane_rms = std::sqrt(square_sum / double(board.size()));
  result.outline_rms = outline->rms;
  const Eigen::Vector3d du = spec.square_m * lift(along), dv = spec.square_m * lift(across);
  for (int r = 0; r < spec.rows; ++r)
    for (int c = 0; c < spec.cols; ++c)
      result.corners.push_back(result.centre + (c - 0.5 * (spec.cols - 1)) * du + (r - 0.5 * (spec.rows - 1)) * dv);
  return result;
}

}  // namespace raves
