#include "raves/mapping/plane_map.hpp"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <nanoflann.hpp>

namespace raves::mapping {
namespace {

struct PointAdaptor {
  const std::vector<Eigen::Vector3f>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][int(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointAdaptor>, PointAdaptor, 3,
                                                 std::uint32_t>;

}  // namespace

struct PlaneMap::Impl {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> normals;  ///< zero where no plane fits
  PointAdaptor adaptor;
  std::unique_ptr<Tree> tree;

  Impl(std::vector<Eigen::Vector3f> p, const PlaneFitOptions& options) : points(std::move(p)), adaptor{&points} {
    tree = std::make_unique<Tree>(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    normals.assign(points.size(), Eigen::Vector3f::Zero());
    if (points.empty()) return;
    tree->buildIndex();
    const std::size_t k = std::size_t(std::max(options.neighbours, 3));
    const float max_d2 = options.max_radius_m * options.max_radius_m;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 2048), [&](const tbb::blocked_range<std::size_t>& r) {
      std::vector<std::uint32_t> idx(k);
      std::vector<float> d2(k);
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        std::size_t found = tree->knnSearch(points[i].data(), k, idx.data(), d2.data());
        while (found > 0 && d2[found - 1] > max_d2) --found;  // nearest first
        if (found < 5) continue;
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (std::size_t j = 0; j < found; ++j) mean += points[idx[j]].cast<double>();
        mean /= double(found);
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (std::size_t j = 0; j < found; ++j) {
          const Eigen::Vector3d d = points[idx[j]].cast<double>() - mean;
          cov += d * d.transpose();
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
        const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
        if (!(lambda(1) > options.min_spread * lambda(2)) || lambda(0) > options.max_thickness * lambda(1)) continue;
        normals[i] = eig.eigenvectors().col(0).normalized().cast<float>();
      }
    });
  }
};

PlaneMap::PlaneMap(std::vector<Eigen::Vector3f> points, const PlaneFitOptions& options)
    : impl_(std::make_unique<Impl>(std::move(points), options)) {}
PlaneMap::~PlaneMap() = default;
PlaneMap::PlaneMap(PlaneMap&&) noexcept = default;
PlaneMap& PlaneMap::operator=(PlaneMap&&) noexcept = default;

std::size_t PlaneMap::size() const { return impl_->points.size(); }

std::size_t PlaneMap::planeCount() const {
  std::size_t n = 0;
  for (const auto& normal : impl_->normals) n += normal.squaredNorm() > 0 ? 1 : 0;
  return n;
}

std::optional<MapPlane> PlaneMap::nearestPlane(const Eigen::Vector3f& query, float max_distance) const {
  if (impl_->points.empty()) return std::nullopt;
  std::uint32_t index = 0;
  float d2 = 0;
  if (impl_->tree->knnSearch(query.data(), 1, &index, &d2) != 1 || d2 > max_distance * max_distance) return std::nullopt;
  const Eigen::Vector3f& normal = impl_->normals[index];
  if (normal.squaredNorm() == 0) return std::nullopt;
  return MapPlane{impl_->points[index], normal};
}

}  // namespace raves::mapping
