#include "raves/calib/translation_profile.hpp"

#include "raves/calib/rotation_search.hpp"

namespace raves {

namespace {

// Per axis, the largest doubling move either way that `same` cannot tell from T (`max_shift_m` when none can).
template <typename Same>
Eigen::Vector3d shiftsKeeping(const Eigen::Isometry3d& T, const TranslationProfileOptions& options, Same same) {
  Eigen::Vector3d shifts = Eigen::Vector3d::Constant(options.max_shift_m);
  for (int axis = 0; axis < 3; ++axis) {
    for (double shift = options.first_step_m; shift <= options.max_shift_m * 1.0001; shift *= 2) {
      bool distinguishable = true;
      for (const double sign : {1.0, -1.0}) {
        Eigen::Isometry3d moved = T;
        moved.translation()[axis] += sign * shift;
        distinguishable &= !same(moved);
      }
      if (distinguishable) {
        shifts[axis] = shift / 2;
        break;
      }
    }
  }
  return shifts;
}

int within(const FactorSet& matches, const CameraModel& camera, const Eigen::Isometry3d& T, double max_px) {
  int count = 0;
  for (const PointFactor& f : matches.points) {
    const auto pixel = camera.project(T * f.p_lidar);
    count += pixel && (*pixel - f.q_image).norm() <= max_px;
  }
  return count;
}

}  // namespace

Eigen::Vector3d indistinguishableShifts(const EdgeCloud& edges, const AlignmentScorer& scorer,
                                        const Eigen::Isometry3d& T, const TranslationProfileOptions& options) {
  return indistinguishableShifts({{&edges, &scorer}}, T, options);
}

Eigen::Vector3d indistinguishableShifts(const std::vector<ScoredEdges>& pairs, const Eigen::Isometry3d& T,
                                        const TranslationProfileOptions& options) {
  const double best = polishCandidate(pairs, {T, 0.0}, 0.25, 0.03).score;
  if (!(best > 0)) return Eigen::Vector3d::Constant(options.max_shift_m);
  // The rotation may compensate a shift (far scenes): re-fit it before judging.
  return shiftsKeeping(T, options, [&](const Eigen::Isometry3d& moved) {
    return polishCandidate(pairs, {moved, 0.0}, 0.5, 0.03).score >= options.kept_fraction * best;
  });
}

Eigen::Vector3d indistinguishableShifts(const FactorSet& matches, const CameraModel& camera, const Eigen::Isometry3d& T,
                                        double max_px, const TranslationProfileOptions& options) {
  const int at_best = within(matches, camera, T, max_px);
  if (at_best == 0) return Eigen::Vector3d::Constant(options.max_shift_m);
  OptimiserOptions refit;
  refit.rotation_only = true;
  refit.distribution_weights = false;
  refit.huber_px = max_px;
  return shiftsKeeping(T, options, [&](const Eigen::Isometry3d& moved) {
    const Eigen::Isometry3d refitted = optimise(matches, camera, moved, refit).T_camera_lidar;
    return within(matches, camera, refitted, max_px) >= options.kept_fraction * at_best;
  });
}

}  // namespace raves
