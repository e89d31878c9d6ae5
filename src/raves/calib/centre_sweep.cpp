#include "raves/calib/centre_sweep.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace raves {

std::vector<RotationCandidate> sweepCentres(const std::vector<ScoredEdges>& coarse,
                                            const std::vector<ScoredEdges>& middle,
                                            const std::vector<ScoredEdges>& fine, const Eigen::Isometry3d& start,
                                            const CentreSweepOptions& options) {
  const std::vector<Eigen::Vector3d> centres =
      centreGrid(start.inverse().translation(), options.radius_m, options.step_m);
  const Eigen::Matrix3d R = start.rotation();
  std::vector<RotationCandidate> swept(centres.size());
  tbb::parallel_for(std::size_t(0), centres.size(), [&](std::size_t i) {
    RotationCandidate c;
    c.T_camera_lidar.linear() = R;
    c.T_camera_lidar.translation() = -(R * centres[i]);
    c = polishCandidate(coarse, c, 2.0, 0.5);
    c = polishCandidate(middle, c, 0.5, 0.125, true, 0.05, options.step_m);
    c.score = combinedScore(fine, c.T_camera_lidar);
    swept[i] = c;
  });
  const std::size_t kept = std::min<std::size_t>(swept.size(), std::max(0, options.keep));
  std::partial_sort(swept.begin(), swept.begin() + kept, swept.end(),
                    [](const auto& a, const auto& b) { return a.score > b.score; });
  swept.resize(kept);
  return swept;
}

}  // namespace raves
