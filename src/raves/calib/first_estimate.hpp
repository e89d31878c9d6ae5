#pragma once
// Step 2 of the pipeline: candidate first estimates, with no prior (all of SO(3)) or around a rough guess,
// from a coarse-to-fine search scored by edge alignment. Each candidate is a pose; the verification ranks them.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "raves/calib/rotation_search.hpp"

namespace raves {

struct ImageEdges;

struct FirstEstimateOptions {
  std::optional<Eigen::Isometry3d> initial;  ///< the rough guess, trusted within `initial_radius_deg`
  double initial_radius_deg = 25.0;
};

/// The alignment scorers the search and the verification share: coarse (the grid), middle, fine.
struct SearchScorers {
  SearchScorers(const ImageEdges& image_edges, const CameraModel& camera, double grid_step_deg);
  AlignmentScorer coarse, middle, fine;
};

/// Grid spacing of the rotation search: finer around a guess, whose ball is small.
double searchGridStepDeg(const FirstEstimateOptions& options);

/// Candidates, best first; the guess (when given) is among them.
std::vector<RotationCandidate> findFirstEstimates(const EdgeCloud& lidar_edges, const SearchScorers& scorers,
                                                  const FirstEstimateOptions& options);

}  // namespace raves
