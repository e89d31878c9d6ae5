#include "raves/calib/closer_look.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "raves/core/transform.hpp"

namespace raves {

std::vector<Eigen::Matrix3d> localRotationGrid(const Eigen::Matrix3d& R, double radius_deg, double step_deg) {
  const int n = int(std::floor(radius_deg / step_deg + 1e-9));
  std::vector<Eigen::Matrix3d> grid;
  for (int x = -n; x <= n; ++x)
    for (int y = -n; y <= n; ++y)
      for (int z = -n; z <= n; ++z) {
        const Eigen::Vector3d w = step_deg * Eigen::Vector3d(x, y, z);
        if (w.norm() <= radius_deg + 1e-9) grid.push_back(expSO3(w * kDegToRad) * R);
      }
  return grid;
}

std::vector<RotationCandidate> lookCloser(const std::vector<ScoredEdges>& grid, const std::vector<ScoredEdges>& polish,
                                          const Eigen::Isometry3d& start, const CloserLookOptions& options) {
  const Eigen::Vector3d centre = start.inverse().translation();
  const std::vector<Eigen::Matrix3d> rotations =
      localRotationGrid(start.rotation(), options.radius_deg, options.step_deg);
  std::vector<RotationCandidate> scored(rotations.size());
  tbb::parallel_for(std::size_t(0), rotations.size(), [&](std::size_t i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = rotations[i];
    T.translation() = -(rotations[i] * centre);
    scored[i] = {T, combinedScore(grid, T)};
  });
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  std::vector<RotationCandidate> peaks = distinctPeaks(scored, options.peaks, options.min_peak_separation_deg);
  // Rotation and centre polished together: from the start's centre the sharper peak can sit a little aside.
  constexpr double kCentreStepM = 0.05, kMaxCentreShiftM = 0.25;
  tbb::parallel_for(std::size_t(0), peaks.size(), [&](std::size_t i) {
    peaks[i] = polishCandidate(polish, peaks[i], options.step_deg / 2, options.step_deg / 16, true, kCentreStepM,
                               kMaxCentreShiftM);
  });
  std::sort(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  return peaks;
}

}  // namespace raves
