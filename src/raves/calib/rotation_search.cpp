#include "raves/calib/rotation_search.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "raves/core/transform.hpp"

namespace raves {

std::vector<Eigen::Matrix3d> rotationGrid(double step_deg) {
  const double step = step_deg * kDegToRad;
  // A Fibonacci sphere with one direction per step^2 of solid angle, and rolls every step.
  const int directions = std::max(8, int(std::lround(4 * std::numbers::pi / (step * step))));
  const int rolls = std::max(4, int(std::lround(2 * std::numbers::pi / step)));
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<Eigen::Matrix3d> grid;
  grid.reserve(std::size_t(directions) * rolls);
  for (int i = 0; i < directions; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / directions;
    const double r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d axis(r * std::cos(golden * i), r * std::sin(golden * i), z);  // optical axis, LiDAR frame
    const Eigen::Vector3d helper = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x0 = helper.cross(axis).normalized();
    const Eigen::Vector3d y0 = axis.cross(x0);
    for (int k = 0; k < rolls; ++k) {
      const double a = 2 * std::numbers::pi * k / rolls;
      Eigen::Matrix3d R_lidar_camera;
      R_lidar_camera.col(0) = std::cos(a) * x0 + std::sin(a) * y0;
      R_lidar_camera.col(1) = axis.cross(R_lidar_camera.col(0));
      R_lidar_camera.col(2) = axis;
      grid.push_back(R_lidar_camera.transpose());
    }
  }
  return grid;
}

RotationCandidate polishCandidate(const EdgeCloud& edges, const AlignmentScorer& scorer, RotationCandidate best,
                                  double initial_step_deg, double final_step_deg, bool with_translation,
                                  double translation_step_m) {
  best.score = scorer.score(edges, best.T_camera_lidar);
  const int dims = with_translation ? 6 : 3;
  double step = initial_step_deg * kDegToRad, tstep = translation_step_m;
  while (step >= final_step_deg * kDegToRad * 0.999) {
    bool moved = true;
    for (int round = 0; moved && round < 20; ++round) {
      moved = false;
      for (int k = 0; k < 2 * dims; ++k) {
        Vector6d d = Vector6d::Zero();
        d[k / 2] = (k % 2 ? -1.0 : 1.0) * (k / 2 < 3 ? step : tstep);
        // Rotate about the camera centre so that a rotation step does not also move the camera.
        Eigen::Isometry3d candidate = best.T_camera_lidar;
        if (k / 2 < 3) {
          candidate.linear() = expSO3(d.head<3>()) * candidate.linear();
          candidate.translation() = expSO3(d.head<3>()) * candidate.translation();
        } else {
          candidate.translation() += d.tail<3>();
        }
        const double s = scorer.score(edges, candidate);
        if (s > best.score) {
          best = {candidate, s};
          moved = true;
        }
      }
    }
    step *= 0.5;
    tstep *= 0.5;
  }
  return best;
}

std::vector<RotationCandidate> searchRotations(const EdgeCloud& edges, const std::vector<const AlignmentScorer*>& scorers,
                                               const RotationSearchOptions& options) {
  std::vector<Eigen::Matrix3d> grid = rotationGrid(options.grid_step_deg);
  Eigen::Isometry3d base = options.around.value_or(Eigen::Isometry3d::Identity());
  if (options.around) {
    std::erase_if(grid, [&](const Eigen::Matrix3d& R) {
      return rotationAngleDeg(R * options.around->rotation().transpose()) > options.around_radius_deg;
    });
    grid.push_back(options.around->rotation());
  }
  std::vector<RotationCandidate> scored(grid.size());
  tbb::parallel_for(std::size_t(0), grid.size(), [&](std::size_t i) {
    Eigen::Isometry3d T = base;
    T.linear() = grid[i];
    scored[i] = {T, scorers.front()->score(edges, T)};
  });
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.score > b.score; });

  // Distinct peaks: greedy non-maximum suppression by rotation distance.
  std::vector<RotationCandidate> peaks;
  for (const auto& c : scored) {
    if (int(peaks.size()) >= options.peaks) break;
    const bool distinct = std::none_of(peaks.begin(), peaks.end(), [&](const auto& p) {
      return rotationAngleDeg(p.T_camera_lidar.rotation() * c.T_camera_lidar.rotation().transpose()) <
             options.min_peak_separation_deg;
    });
    if (distinct) peaks.push_back(c);
  }

  // Polish each peak on every finer level, halving the step from the grid's half-spacing.
  tbb::parallel_for(std::size_t(0), peaks.size(), [&](std::size_t i) {
    double step = options.grid_step_deg / 2;
    for (std::size_t level = 0; level < scorers.size(); ++level) {
      const double final_step = step / 4;
      peaks[i] = polishCandidate(edges, *scorers[level], peaks[i], step, final_step);
      step = final_step;
    }
  });
  std::sort(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  return peaks;
}

}  // namespace raves

