#pragma once
// Camera centres swept around a verified pose, the rotation re-fitted at each. Near structure moves as much
// under a degree of rotation as under decimetres of translation, so a pose can settle where the two errors
// cancel; from there neither a rotation polish nor a refinement walks out (measured on a simulated room: 2.3 deg
// and 15 cm off, with the truth's alignment twice as good). Re-fitting the rotation at every centre of a grid
// and ranking on the sharpest map finds the other valley.
#include <vector>

#include "raves/calib/rotation_search.hpp"

namespace raves {

struct CentreSweepOptions {
  double radius_m = 0.6;  ///< centres within this distance of the start's ...
  double step_m = 0.2;    ///< ... on a cubic grid of this spacing
  int keep = 3;           ///< the best this many are returned
};

/// Each centre's rotation is polished from the start's on `coarse`, then the whole pose on `middle` (the centre
/// moving at most one grid step, so that a grid point 10 cm from the right centre still reaches it; measured on
/// a simulated room: 31 cm -> 2 cm instead of staying put); the poses are ranked by `fine` (each list: every
/// pair's edges and scorer). Returns the `keep` best, best first, scored on `fine`.
std::vector<RotationCandidate> sweepCentres(const std::vector<ScoredEdges>& coarse,
                                            const std::vector<ScoredEdges>& middle,
                                            const std::vector<ScoredEdges>& fine, const Eigen::Isometry3d& start,
                                            const CentreSweepOptions& options = {});

}  // namespace raves
