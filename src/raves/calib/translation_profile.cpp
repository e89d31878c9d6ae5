#include "raves/calib/translation_profile.hpp"

#include "raves/calib/rotation_search.hpp"

namespace raves {

Eigen::Vector3d indistinguishableShifts(const EdgeCloud& edges, const AlignmentScorer& scorer,
                                        const Eigen::Isometry3d& T, const TranslationProfileOptions& options) {
  return indistinguishableShifts({{&edges, &scorer}}, T, options);
}

Eigen::Vector3d indistinguishableShifts(const std::vector<ScoredEdges>& pairs, const Eigen::Isometry3d& T,
                                        const TranslationProfileOptions& options) {
  const double best = polishCandidate(pairs, {T, 0.0}, 0.25, 0.03).score;
  Eigen::Vector3d shifts = Eigen::Vector3d::Constant(options.max_shift_m);
  if (!(best > 0)) return shifts;
  for (int axis = 0; axis < 3; ++axis) {
    for (double shift = options.first_step_m; shift <= options.max_shift_m * 1.0001; shift *= 2) {
      bool distinguishable = true;
      for (const double sign : {1.0, -1.0}) {
        RotationCandidate moved{T, 0.0};
        moved.T_camera_lidar.translation()[axis] += sign * shift;
        // The rotation may compensate a shift (far scenes): re-fit it before judging.
        distinguishable &= polishCandidate(pairs, moved, 0.5, 0.03).score < options.kept_fraction * best;
      }
      if (distinguishable) {
        shifts[axis] = shift / 2;
        break;
      }
    }
  }
  return shifts;
}

}  // namespace raves
