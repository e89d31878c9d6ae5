#pragma once
// A closer look around a verified pose: every rotation within a basin's radius on a one-degree grid, scored on
// a sharper map than the search's grids. The search scores its grids on maps blurred to half their spacing, and
// on such a map a broad hill some degrees from the truth can outscore the truth's narrow peak, which the search's
// polish then never climbs (measured on a simulated room: the search's best cells 7-10 deg off, the truth scoring
// below one of them on the coarse map and above all of them on the sharper one).
#include <vector>

#include "raves/calib/rotation_search.hpp"

namespace raves {

struct CloserLookOptions {
  double radius_deg = 12.0;  ///< rotations within this angle of the start's (a basin: as the search separates peaks)
  double step_deg = 1.0;     ///< spacing of the grid; the map that scores it should be blurred by about half of it
  int peaks = 2;             ///< the best distinct rotations returned ...
  double min_peak_separation_deg = 4.0;  ///< ... at least this far apart
};

/// Rotations within `radius_deg` of R on a cubic grid of `step_deg` in its tangent space (R itself included).
std::vector<Eigen::Matrix3d> localRotationGrid(const Eigen::Matrix3d& R, double radius_deg, double step_deg);

/// The grid around `start`'s rotation, each rotation from `start`'s camera centre, scored on `grid` (every pair's
/// edges and scorer); the best distinct peaks are polished, rotation and centre, on `polish`. Best first.
std::vector<RotationCandidate> lookCloser(const std::vector<ScoredEdges>& grid, const std::vector<ScoredEdges>& polish,
                                          const Eigen::Isometry3d& start, const CloserLookOptions& options = {});

}  // namespace raves
