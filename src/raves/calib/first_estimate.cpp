#include "raves/calib/first_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "raves/core/transform.hpp"
#include "raves/features/image_edges.hpp"

namespace raves {

namespace {

// Pixels per radian near the image centre, for choosing blur widths in angular terms.
double pixelsPerRadian(const CameraModel& camera) {
  const auto a = camera.project({0.0, 0.0, 1.0});
  const auto b = camera.project({std::tan(0.01), 0.0, 1.0});
  return (a && b) ? (*b - *a).norm() / 0.01 : camera.width() / 2.0;
}

AlignmentScorer scorer(const ImageEdges& edges, const CameraModel& camera, double max_width_px, double sigma_deg) {
  const double scale = std::min(1.0, max_width_px / camera.width());
  return AlignmentScorer(edges, camera, scale, std::max(1.0, sigma_deg * kDegToRad * pixelsPerRadian(camera) * scale));
}

}  // namespace

// The alignment peak is only about two blur widths wide (measured on simulated scenes: coarser maps flatten it
// into the chance level), so the grid is scored on maps whose blur matches half its spacing.
SearchScorers::SearchScorers(const ImageEdges& image_edges, const CameraModel& camera, double grid_step_deg)
    : coarse(scorer(image_edges, camera, 640.0, 0.5 * grid_step_deg)),
      middle(scorer(image_edges, camera, 960.0, 0.6)),
      fine(scorer(image_edges, camera, 1600.0, 0.25)) {}

double searchGridStepDeg(const FirstEstimateOptions& options) { return options.initial ? 2.0 : 3.0; }

std::vector<RotationCandidate> findFirstEstimates(const EdgeCloud& lidar_edges, const SearchScorers& scorers,
                                                  const FirstEstimateOptions& options) {
  const EdgeCloud search_edges = subsampled(lidar_edges, options.initial ? 1500 : 600);
  RotationSearchOptions search;
  search.grid_step_deg = searchGridStepDeg(options);
  if (options.initial) {
    search.around = options.initial;
    search.around_radius_deg = options.initial_radius_deg;
  }
  std::vector<RotationCandidate> candidates =
      searchRotations(search_edges, {&scorers.coarse, &scorers.middle, &scorers.fine}, search);
  if (options.initial) {
    // The guess itself competes too: the search may only replace it with something that verifies better.
    candidates.insert(candidates.begin(), {*options.initial, scorers.fine.score(search_edges, *options.initial)});
  }
  return candidates;
}

}  // namespace raves
