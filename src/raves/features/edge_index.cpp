#include "raves/features/edge_index.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

#include "raves/features/image_edges.hpp"

namespace raves {
namespace {

struct PointAdaptor {
  const std::vector<Eigen::Vector2f>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][int(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointAdaptor>, PointAdaptor, 2,
                                                 std::uint32_t>;

}  // namespace

struct EdgeIndex::Impl {
  std::vector<Eigen::Vector2f> points;
  PointAdaptor adaptor;
  std::unique_ptr<Tree> tree;

  explicit Impl(std::vector<Eigen::Vector2f> p) : points(std::move(p)), adaptor{&points} {
    tree = std::make_unique<Tree>(2, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    if (!points.empty()) tree->buildIndex();
  }
};

EdgeIndex::EdgeIndex(std::vector<Eigen::Vector2f> points) : impl_(std::make_unique<Impl>(std::move(points))) {}

static std::vector<Eigen::Vector2f> positionsOf(const ImageEdges& edges) {
  std::vector<Eigen::Vector2f> p;
  p.reserve(edges.pixels.size());
  for (const auto& e : edges.pixels) p.push_back(e.position);
  return p;
}

EdgeIndex::EdgeIndex(const ImageEdges& edges) : EdgeIndex(positionsOf(edges)) {}
EdgeIndex::~EdgeIndex() = default;
EdgeIndex::EdgeIndex(EdgeIndex&&) noexcept = default;
EdgeIndex& EdgeIndex::operator=(EdgeIndex&&) noexcept = default;

std::size_t EdgeIndex::size() const { return impl_->points.size(); }
const std::vector<Eigen::Vector2f>& EdgeIndex::points() const { return impl_->points; }

std::vector<EdgeNeighbour> EdgeIndex::nearest(const Eigen::Vector2f& query, int k, float radius) const {
  std::vector<EdgeNeighbour> out;
  if (impl_->points.empty() || k <= 0) return out;
  const std::size_t n = std::min<std::size_t>(std::size_t(k), impl_->points.size());
  std::vector<std::uint32_t> idx(n);
  std::vector<float> d2(n);
  const float q[2] = {query.x(), query.y()};
  const std::size_t found = impl_->tree->knnSearch(q, n, idx.data(), d2.data());
  for (std::size_t i = 0; i < found; ++i) {
    const float d = std::sqrt(d2[i]);
    if (radius > 0.0f && d > radius) break;
    out.push_back({idx[i], d});
  }
  return out;
}

std::vector<EdgeNeighbour> EdgeIndex::within(const Eigen::Vector2f& query, float radius) const {
  std::vector<EdgeNeighbour> out;
  if (impl_->points.empty() || radius <= 0.0f) return out;
  std::vector<std::pair<std::uint32_t, float>> matches;
  const float q[2] = {query.x(), query.y()};
  nanoflann::SearchParams params;
  params.sorted = true;
  impl_->tree->radiusSearch(q, radius * radius, matches, params);
  out.reserve(matches.size());
  for (const auto& [i, d2] : matches) out.push_back({i, std::sqrt(d2)});
  return out;
}

std::optional<LocalEdgeLine> fitLine2D(const std::vector<Eigen::Vector2f>& points) {
  if (points.size() < 2) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p.cast<double>();
  mean /= double(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d d = p.cast<double>() - mean;
    cov += d * d.transpose();
  }
  cov /= double(points.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const double lmin = std::max(0.0, eig.eigenvalues()(0)), lmax = eig.eigenvalues()(1);
  if (!(lmax > 1e-12)) return std::nullopt;
  LocalEdgeLine line;
  line.point = mean.cast<float>();
  line.normal = eig.eigenvectors().col(0).normalized().cast<float>();
  line.direction = eig.eigenvectors().col(1).normalized().cast<float>();
  line.rms = float(std::sqrt(lmin));
  line.linearity = float(1.0 - lmin / lmax);
  line.count = int(points.size());
  return line;
}

std::optional<LocalEdgeLine> EdgeIndex::fitLine(const Eigen::Vector2f& query, const EdgeLineFitOptions& options) const {
  const auto neighbours = nearest(query, options.k, options.radius);
  if (int(neighbours.size()) < std::max(2, options.min_count)) return std::nullopt;
  std::vector<Eigen::Vector2f> pts;
  pts.reserve(neighbours.size());
  for (const auto& n : neighbours) pts.push_back(impl_->points[n.index]);
  auto line = fitLine2D(pts);
  if (!line || line->linearity < options.min_linearity) return std::nullopt;
  return line;
}

}  // namespace raves
