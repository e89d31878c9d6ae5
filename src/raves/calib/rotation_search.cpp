#include "raves/calib/rotation_search.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "raves/core/transform.hpp"

namespace raves {

namespace {

bool fartherThan(const Eigen::Matrix3d& R, const Eigen::Matrix3d& around, double radius_deg) {
  return rotationAngleDeg(R * around.transpose()) > radius_deg;
}

}  // namespace

std::vector<Eigen::Matrix3d> rotationGrid(double step_deg, const std::optional<Eigen::Matrix3d>& around,
                                          double radius_deg) {
  const double step = step_deg * kDegToRad;
  // A Fibonacci sphere with one direction per step^2 of solid angle, and rolls every step.
  const int directions = std::max(8, int(std::lround(4 * std::numbers::pi / (step * step))));
  const int rolls = std::max(4, int(std::lround(2 * std::numbers::pi / step)));
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  // A rotation is at least as far from `around` as its optical axis is from around's: whole rolls are skipped
  // (a hundredth of a degree to spare, so that the test below alone decides near the bound).
  const double min_axis_cos = around ? std::cos((radius_deg + 0.01) * kDegToRad) : -2.0;
  std::vector<Eigen::Matrix3d> grid;
  if (!around) grid.reserve(std::size_t(directions) * rolls);
  for (int i = 0; i < directions; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / directions;
    const double r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d axis(r * std::cos(golden * i), r * std::sin(golden * i), z);  // optical axis, LiDAR frame
    if (around && axis.dot(around->row(2).transpose()) < min_axis_cos) continue;
    const Eigen::Vector3d helper = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x0 = helper.cross(axis).normalized();
    const Eigen::Vector3d y0 = axis.cross(x0);
    for (int k = 0; k < rolls; ++k) {
      const double a = 2 * std::numbers::pi * k / rolls;
      Eigen::Matrix3d R_lidar_camera;
      R_lidar_camera.col(0) = std::cos(a) * x0 + std::sin(a) * y0;
      R_lidar_camera.col(1) = axis.cross(R_lidar_camera.col(0));
      R_lidar_camera.col(2) = axis;
      const Eigen::Matrix3d R_camera_lidar = R_lidar_camera.transpose();
      if (around && fartherThan(R_camera_lidar, *around, radius_deg)) continue;
      grid.push_back(R_camera_lidar);
    }
  }
  return grid;
}

std::vector<Eigen::Matrix3d> directionAlignedRotations(const std::vector<LineDirection>& lidar,
                                                       const std::vector<LineDirection>& image, double step_deg) {
  std::vector<Eigen::Matrix3d> rotations;
  const int steps = std::max(1, int(std::lround(360.0 / step_deg)));
  for (const auto& l : lidar)
    for (const auto& c : image)
      for (const double sign : {1.0, -1.0}) {
        const Eigen::Vector3d target = sign * c.direction;
        const Eigen::Matrix3d onto = Eigen::Quaterniond::FromTwoVectors(l.direction, target).toRotationMatrix();
        for (int k = 0; k < steps; ++k)
          rotations.push_back(Eigen::AngleAxisd(2 * std::numbers::pi * k / steps, target).toRotationMatrix() * onto);
      }
  return rotations;
}

std::vector<Eigen::Vector3d> centreGrid(const Eigen::Vector3d& middle, double radius_m, double step_m) {
  const int n = step_m > 0 ? int(std::floor(radius_m / step_m + 1e-9)) : 0;
  std::vector<Eigen::Vector3d> centres;
  for (int x = -n; x <= n; ++x)
    for (int y = -n; y <= n; ++y)
      for (int z = -n; z <= n; ++z) {
        const Eigen::Vector3d offset = step_m * Eigen::Vector3d(x, y, z);
        if (offset.norm() <= radius_m + 1e-9) centres.push_back(middle + offset);
      }
  return centres;
}

std::vector<RotationCandidate> distinctPeaks(const std::vector<RotationCandidate>& best_first, int count,
                                             double min_separation_deg) {
  std::vector<RotationCandidate> peaks;
  for (const RotationCandidate& c : best_first) {
    if (int(peaks.size()) >= count) break;
    const bool distinct = std::none_of(peaks.begin(), peaks.end(), [&](const RotationCandidate& p) {
      return rotationAngleDeg(p.T_camera_lidar.rotation() * c.T_camera_lidar.rotation().transpose()) <
             min_separation_deg;
    });
    if (distinct) peaks.push_back(c);
  }
  return peaks;
}

RotationCandidate polishCandidate(const EdgeCloud& edges, const AlignmentScorer& scorer, RotationCandidate start,
                                  double initial_step_deg, double final_step_deg, bool with_translation,
                                  double translation_step_m, double max_centre_shift_m) {
  return polishCandidate({{&edges, &scorer}}, start, initial_step_deg, final_step_deg, with_translation,
                         translation_step_m, max_centre_shift_m);
}

RotationCandidate polishCandidate(const std::vector<ScoredEdges>& pairs, RotationCandidate best,
                                  double initial_step_deg, double final_step_deg, bool with_translation,
                                  double translation_step_m, double max_centre_shift_m) {
  best.score = combinedScore(pairs, best.T_camera_lidar);
  const Eigen::Vector3d start_centre = best.T_camera_lidar.inverse().translation();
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
          if ((candidate.inverse().translation() - start_centre).norm() > max_centre_shift_m) continue;
        }
        const double s = combinedScore(pairs, candidate);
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

RotationCandidate searchCentre(const EdgeCloud& edges, const std::vector<const AlignmentScorer*>& scorers,
                               RotationCandidate start, double radius_m, double step_m) {
  std::vector<std::vector<ScoredEdges>> rounds;
  for (const AlignmentScorer* scorer : scorers) rounds.push_back({{&edges, scorer}});
  return searchCentre(rounds, start, radius_m, step_m);
}

RotationCandidate searchCentre(const std::vector<std::vector<ScoredEdges>>& rounds, RotationCandidate start,
                               double radius_m, double step_m) {
  RotationCandidate best = start;
  for (const std::vector<ScoredEdges>& pairs : rounds) {
    best.score = combinedScore(pairs, best.T_camera_lidar);
    const Eigen::Matrix3d R = best.T_camera_lidar.rotation();
    const std::vector<Eigen::Vector3d> centres =
        centreGrid(best.T_camera_lidar.inverse().translation(), radius_m, step_m);
    std::vector<double> scores(centres.size());
    tbb::parallel_for(std::size_t(0), centres.size(), [&](std::size_t i) {
      Eigen::Isometry3d T = best.T_camera_lidar;
      T.translation() = -(R * centres[i]);
      scores[i] = combinedScore(pairs, T);
    });
    const std::size_t top = std::max_element(scores.begin(), scores.end()) - scores.begin();
    if (scores[top] > best.score) {
      best.T_camera_lidar.translation() = -(R * centres[top]);
      best.score = scores[top];
    }
    best = polishCandidate(pairs, best, 1.0, 0.125);
    radius_m /= 3;
    step_m /= 3;
  }
  // A blurred score's peak can sit decimetres from the sharp one: keep the start when, polished, it scores
  // better on the finest map.
  const RotationCandidate kept = polishCandidate(rounds.back(), start, 1.0, 0.125);
  return kept.score > best.score ? kept : best;
}

std::vector<RotationCandidate> searchRotations(const EdgeCloud& edges, const std::vector<const AlignmentScorer*>& scorers,
                                               const RotationSearchOptions& options) {
  std::optional<Eigen::Matrix3d> around_rotation;
  if (options.around) around_rotation = options.around->rotation();
  std::vector<Eigen::Matrix3d> grid = options.rotations.empty()
                                          ? rotationGrid(options.grid_step_deg, around_rotation, options.around_radius_deg)
                                          : options.rotations;
  Eigen::Vector3d middle = Eigen::Vector3d::Zero();
  if (options.around) {
    if (!options.rotations.empty())
      std::erase_if(grid, [&](const Eigen::Matrix3d& R) {
        return fartherThan(R, *around_rotation, options.around_radius_deg);
      });
    grid.push_back(options.around->rotation());
    middle = options.around->inverse().translation();
  }
  const std::vector<Eigen::Vector3d> centres = centreGrid(middle, options.centre_radius_m, options.centre_step_m);
  // Each rotation keeps its best centre: peaks are then distinct rotations, each with where it looks from.
  // Rotations in a row that share an optical axis (the uniform grid's rolls about it) score only the points that
  // may image along that axis, with the same result: most of a spinning LiDAR's edges lie outside any one view.
  std::vector<std::size_t> runs;  // where each run of a shared optical axis begins, then the end
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (i == 0 || grid[i].row(2) != grid[i - 1].row(2)) runs.push_back(i);
  runs.push_back(grid.size());
  const AlignmentScorer& scorer = *scorers.front();
  std::vector<RotationCandidate> scored(grid.size());
  tbb::parallel_for(std::size_t(0), runs.size() - 1, [&](std::size_t run) {
    const std::size_t begin = runs[run], end = runs[run + 1];
    const bool shared = end - begin > 1;  // a lone rotation gains nothing from the selection
    for (const Eigen::Vector3d& c : centres) {
      const EdgeCloud in_view = shared ? scorer.mayImage(edges, grid[begin].row(2).transpose(), c) : EdgeCloud{};
      const std::vector<double> scores = scorer.scoreRolls(shared ? in_view : edges,
                                                           std::span(grid).subspan(begin, end - begin), c, edges.size());
      for (std::size_t i = begin; i < end; ++i) {
        const double s = scores[i - begin];
        if (s > scored[i].score || &c == &centres.front()) {
          scored[i].T_camera_lidar.linear() = grid[i];
          scored[i].T_camera_lidar.translation() = -(grid[i] * c);
          scored[i].score = s;
        }
      }
    }
  });
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.score > b.score; });

  std::vector<RotationCandidate> peaks = distinctPeaks(scored, options.peaks, options.min_peak_separation_deg);

  // Polish each peak on every finer level, halving the step from the grid's half-spacing.
  tbb::parallel_for(std::size_t(0), peaks.size(), [&](std::size_t i) {
    double step = options.grid_step_deg / 2;
    for (std::size_t level = 0; level < scorers.size(); ++level) {
      const double final_step = step / 4;
      peaks[i] = polishCandidate(edges, *scorers[level], peaks[i], step, final_step, centres.size() > 1,
                                 options.centre_step_m * step / options.grid_step_deg, options.centre_step_m);
      step = final_step;
    }
  });
  std::sort(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  return peaks;
}

RotationCandidate searchCentreAndRotation(const std::vector<ScoredEdges>& coarse,
                                          const std::vector<std::vector<ScoredEdges>>& rounds, RotationCandidate start,
                                          double radius_m, double step_m, int keep) {
  const Eigen::Matrix3d R = start.T_camera_lidar.rotation();
  const std::vector<Eigen::Vector3d> centres =
      centreGrid(start.T_camera_lidar.inverse().translation(), radius_m, step_m);
  std::vector<RotationCandidate> polished(centres.size());
  tbb::parallel_for(std::size_t(0), centres.size(), [&](std::size_t i) {
    RotationCandidate c;
    c.T_camera_lidar.linear() = R;
    c.T_camera_lidar.translation() = -(R * centres[i]);
    polished[i] = polishCandidate(coarse, c, 2.0, 0.5);
  });
  std::sort(polished.begin(), polished.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  RotationCandidate best = searchCentre(rounds, start, radius_m, step_m / 2.5);
  std::vector<Eigen::Vector3d> tried;
  for (const RotationCandidate& p : polished) {
    if (int(tried.size()) >= keep) break;
    const Eigen::Vector3d c = p.T_camera_lidar.inverse().translation();
    if (std::any_of(tried.begin(), tried.end(), [&](const auto& t) { return (t - c).norm() < 1.5 * step_m; })) continue;
    tried.push_back(c);
    const RotationCandidate located = searchCentre(rounds, p, step_m, step_m / 5);
    if (located.score > best.score) best = located;
  }
  return best;
}

}  // namespace raves
