#pragma once
// What one (cloud, image) pair gives the calibration, prepared once: the cloud's points within range, its LiDAR
// edges (all, and in two halves on different structures: one to fit, one held out to judge), the image's edge
// pyramid, the alignment scorers and vanishing directions the search uses.
#include <vector>

#include "raves/calib/edge_pyramid.hpp"
#include "raves/calib/first_estimate.hpp"
#include "raves/calib/lidar_edges.hpp"
#include "raves/calib/refine_edges.hpp"

namespace raves {

/// The finite points of `cloud` within [min_range, max_range] of the LiDAR.
PointCloud rangeFiltered(const PointCloud& cloud, double min_range, double max_range);

/// Holds pointers into itself (the edge groups): built in place, never copied.
struct PairEvidence {
  PairEvidence(PointCloud filtered_cloud, const ImageU8& image, const CameraModel& camera);
  PairEvidence(const PairEvidence&) = delete;
  PairEvidence& operator=(const PairEvidence&) = delete;

  PointCloud cloud;
  LidarEdges edges_by_kind;
  EdgeCloud lidar_edges;  ///< every kind
  EdgePyramid pyramid;
  SearchScorers scorers;
  std::vector<LineDirection> vanishing;
  LidarEdges fit, held_out;  ///< the halves
  EdgeCloud held_out_sample, search_sample;  ///< of the edges that judge an alignment (LidarEdges::scoring)

  /// The fit halves, and every edge, for the refinement.
  PairEdges fitEdges() const;
  PairEdges allEdges() const;
};

}  // namespace raves
