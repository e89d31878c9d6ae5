#pragma once
// Step 2 of the pipeline: candidate first estimates, with no prior (all of SO(3)) or around a rough guess.
// Two searches scored by edge alignment feed one list: a uniform rotation grid, and the rotations that align a
// dominant LiDAR line direction with an image vanishing direction, each tried from a grid of camera centres
// (one free angle leaves the budget to search where the camera sits). With a guess, both run with no prior and
// again, finer, around the guess; only candidates the guess allows stay. The verification ranks them.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "raves/calib/rotation_search.hpp"
#include "raves/features/line_directions.hpp"

namespace raves {

struct ImageEdges;

struct FirstEstimateOptions {
  std::optional<Eigen::Isometry3d> initial;  ///< the rough guess, trusted within `initial_radius_deg`
  double initial_radius_deg = 25.0;
  double initial_trust_m = 1.0;  ///< candidates whose camera centre is farther from the guess's are dropped
  /// Camera centres tried by the direction-aligned search: within this radius of the LiDAR origin (of the
  /// guess's centre when given, with `initial_centre_radius_m`), on a grid of this step.
  double centre_radius_m = 0.5;
  double initial_centre_radius_m = 0.75;
  double centre_step_m = 0.25;
};

/// The alignment scorers the search and the verification share: coarse (the grids, with no prior and around a
/// guess), middle, fine.
struct SearchScorers {
  SearchScorers(const ImageEdges& image_edges, const CameraModel& camera);
  AlignmentScorer coarse, coarse_near_guess, middle, fine;
};

/// Whether a candidate lies within what the guess is trusted to (always, with no guess), that trust widened by
/// the factor `slack`.
bool allowedByGuess(const Eigen::Isometry3d& T_camera_lidar, const FirstEstimateOptions& options, double slack = 1.0);

/// How much farther than the guess's trust a candidate may lie before it is verified: a search peak or a pose
/// from matches still moves when its centre is located and it is refined, and only where it ends is bounded (a
/// simulated dense scan's right candidate lay 32 deg from a guess 20 deg from the truth).
inline constexpr double kUnverifiedGuessSlack = 1.4;

/// Candidates, best first; the guess (when given) is among them. `image_directions` are the image's vanishing
/// directions (camera frame).
std::vector<RotationCandidate> findFirstEstimates(const EdgeCloud& lidar_edges,
                                                  const std::vector<LineDirection>& image_directions,
                                                  const SearchScorers& scorers, const FirstEstimateOptions& options);

}  // namespace raves
