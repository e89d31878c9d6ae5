#include "raves/calib/pair_evidence.hpp"

#include <cmath>

namespace raves {

namespace {

// Two halves of the edges on different structures: 1 m cells in a 3D checkerboard pattern.
std::pair<EdgeCloud, EdgeCloud> splitByStructure(const EdgeCloud& edges) {
  std::pair<EdgeCloud, EdgeCloud> halves;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Eigen::Vector3i cell = edges.points[i].array().floor().cast<int>();
    EdgeCloud& half = (cell.sum() & 1) ? halves.second : halves.first;
    half.points.push_back(edges.points[i]);
    half.directions.push_back(edges.directions[i]);
  }
  return halves;
}

std::pair<LidarEdges, LidarEdges> splitByStructure(const LidarEdges& edges) {
  auto [fit_depth, held_out_depth] = splitByStructure(edges.depth);
  auto [fit_ring, held_out_ring] = splitByStructure(edges.ring);
  auto [fit_intensity, held_out_intensity] = splitByStructure(edges.intensity);
  return {LidarEdges{std::move(fit_depth), std::move(fit_ring), std::move(fit_intensity)},
          LidarEdges{std::move(held_out_depth), std::move(held_out_ring), std::move(held_out_intensity)}};
}

}  // namespace

PointCloud rangeFiltered(const PointCloud& input, double min_range, double max_range) {
  PointCloud cloud = input;
  removeNonFinite(cloud);
  std::vector<std::size_t> keep;
  keep.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float r = cloud.points[i].norm();
    if (std::isfinite(r) && r >= min_range && r <= max_range) keep.push_back(i);
  }
  return cloud.select(keep);
}

PairEvidence::PairEvidence(PointCloud filtered_cloud, const ImageU8& image, const CameraModel& camera)
    : cloud(std::move(filtered_cloud)),
      edges_by_kind(extractLidarEdges(cloud)),
      lidar_edges(edges_by_kind.all()),
      pyramid(image, camera),
      scorers(pyramid.finest().edges, camera),
      vanishing(vanishingDirections(vanishingSegments(image), camera)) {
  std::tie(fit, held_out) = splitByStructure(edges_by_kind);
  // The judge sees nearly every held-out edge: on HDL-64 sweeps the truth stood out of random poses by twice as
  // many standard deviations with all their ring edges as with 1500 of them (measured on six KITTI frames), and
  // from a 10-deg guess 11 of 21 real pairs ended right instead of 10.
  held_out_sample = subsampled(held_out.scoring(), 20000);
  search_sample = subsampled(edges_by_kind.scoring(), 1500);
}

PairEdges PairEvidence::fitEdges() const { return {fit.groups(), &pyramid}; }
PairEdges PairEvidence::allEdges() const { return {edges_by_kind.groups(), &pyramid}; }

}  // namespace raves
