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

// Grid spacings of the searches: finer around a guess, whose ball is small.
constexpr double kGridStepDeg = 3.0, kGuessGridStepDeg = 2.0;

// Both searches, over all rotations from centres near the LiDAR or within a guess's ball from centres near its
// camera centre; `coarse` scores their grids.
std::vector<RotationCandidate> searchBoth(const EdgeCloud& lidar_edges, const std::vector<LineDirection>& image_directions,
                                          const AlignmentScorer& coarse, const SearchScorers& scorers,
                                          const std::optional<Eigen::Isometry3d>& around,
                                          const FirstEstimateOptions& options) {
  const EdgeCloud search_edges = subsampled(lidar_edges, around ? 1500 : 600);
  const std::vector<const AlignmentScorer*> levels{&coarse, &scorers.middle, &scorers.fine};
  RotationSearchOptions uniform;
  uniform.grid_step_deg = around ? kGuessGridStepDeg : kGridStepDeg;
  if (around) {
    uniform.around = around;
    uniform.around_radius_deg = options.initial_radius_deg;
  }
  std::vector<RotationCandidate> candidates = searchRotations(search_edges, levels, uniform);

  RotationSearchOptions aligned = uniform;
  aligned.rotations = directionAlignedRotations(edgeDirections(subsampled(lidar_edges, 4000).directions),
                                                image_directions, aligned.grid_step_deg);
  aligned.centre_radius_m = around ? options.initial_centre_radius_m : options.centre_radius_m;
  aligned.centre_step_m = options.centre_step_m;
  aligned.peaks = 48;
  if (!aligned.rotations.empty()) {
    const auto more = searchRotations(search_edges, levels, aligned);
    candidates.insert(candidates.end(), more.begin(), more.end());
  }
  return candidates;
}

}  // namespace

// The alignment peak is only about two blur widths wide (measured on simulated scenes: coarser maps flatten it
// into the chance level), so each grid is scored on maps whose blur matches half its spacing.
SearchScorers::SearchScorers(const ImageEdges& image_edges, const CameraModel& camera)
    : coarse(scorer(image_edges, camera, 640.0, 0.5 * kGridStepDeg)),
      coarse_near_guess(scorer(image_edges, camera, 640.0, 0.5 * kGuessGridStepDeg)),
      middle(scorer(image_edges, camera, 960.0, 0.6)),
      fine(scorer(image_edges, camera, 1600.0, 0.25)) {}

bool allowedByGuess(const Eigen::Isometry3d& T, const FirstEstimateOptions& options, double slack) {
  if (!options.initial) return true;
  const Eigen::Isometry3d& guess = *options.initial;
  return rotationAngleDeg(T.rotation() * guess.rotation().transpose()) <= slack * options.initial_radius_deg &&
         (T.inverse().translation() - guess.inverse().translation()).norm() <= slack * options.initial_trust_m;
}

std::vector<RotationCandidate> findFirstEstimates(const EdgeCloud& lidar_edges,
                                                  const std::vector<LineDirection>& image_directions,
                                                  const SearchScorers& scorers, const FirstEstimateOptions& options) {
  std::vector<RotationCandidate> candidates =
      searchBoth(lidar_edges, image_directions, scorers.coarse, scorers, std::nullopt, options);
  if (options.initial) {
    // The search with no prior finds rotations the finer search around the guess can miss (measured on
    // simulated rooms); only its candidates within the guess's trust, widened by the slack, stay.
    const Eigen::Isometry3d& guess = *options.initial;
    std::erase_if(candidates, [&](const RotationCandidate& c) {
      return !allowedByGuess(c.T_camera_lidar, options, kUnverifiedGuessSlack);
    });
    const auto near = searchBoth(lidar_edges, image_directions, scorers.coarse_near_guess, scorers, guess, options);
    candidates.insert(candidates.end(), near.begin(), near.end());
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  if (options.initial) {
    // The guess itself competes too: the search may only replace it with something that verifies better.
    candidates.insert(candidates.begin(),
                      {*options.initial, scorers.fine.score(subsampled(lidar_edges, 1500), *options.initial)});
  }
  return candidates;
}

}  // namespace raves
