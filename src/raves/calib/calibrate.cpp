#include "raves/calib/calibrate.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "raves/calib/edge_pyramid.hpp"
#include "raves/calib/lidar_edges.hpp"
#include "raves/calib/refine_edges.hpp"
#include "raves/calib/first_estimate.hpp"
#include "raves/calib/matched_evidence.hpp"
#include "raves/calib/translation_profile.hpp"
#include "raves/calib/uncertainty.hpp"

namespace raves {

namespace {

class StageClock {
 public:
  explicit StageClock(CalibrationResult& result) : result_(result) {}
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    result_.stage_seconds[stage] = std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  CalibrationResult& result_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

CalibrationResult failed(CalibrationResult result, std::string reason) {
  result.ok = false;
  result.failure_reason = std::move(reason);
  return result;
}

PointCloud rangeFiltered(const PointCloud& cloud, double min_range, double max_range) {
  std::vector<std::size_t> keep;
  keep.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float r = cloud.points[i].norm();
    if (std::isfinite(r) && r >= min_range && r <= max_range) keep.push_back(i);
  }
  return cloud.select(keep);
}

// Two halves of the edges on different structures: 1 m cells in a 3D checkerboard pattern.
std::pair<EdgeCloud, EdgeCloud> splitByStructure(const EdgeCloud& edges) {
  std::pair<EdgeCloud, EdgeCloud> halves;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Eigen::Vector3i cell = edges.points[i].array().floor().cast<int>();
    EdgeCloud& half = (cell.sum() & 1) ? halves.second : halves.first;
    half.points.push_back(edges.points[i]);
    half.directions.push_back(edges.directions[i]);
  }
  return halves;
}

}  // namespace

CalibrationResult calibrate(const PointCloud& input_cloud, const ImageU8& image, const CameraModel& camera,
                            const CalibrationOptions& options, CalibrationDiagnostics* diagnostics) {
  CalibrationResult result;
  StageClock clock(result);
  auto progress = [&](const std::string& stage, double fraction) {
    if (options.progress) options.progress(stage, fraction);
  };

  // 1. Pre-processing.
  progress("preprocess", 0.0);
  PointCloud cloud = input_cloud;
  removeNonFinite(cloud);
  cloud = rangeFiltered(cloud, options.min_range_m, options.max_range_m);
  if (cloud.size() < 500) return failed(result, "too few valid points in the cloud (" + std::to_string(cloud.size()) + ")");
  clock.lap("preprocess");

  // 2. Features: LiDAR edges and image edges.
  progress("features", 0.0);
  const LidarEdges edges_by_kind = extractLidarEdges(cloud);
  const EdgeCloud lidar_edges = edges_by_kind.all();
  result.feature_counts["lidar_depth_edge_points"] = int(edges_by_kind.depth.size());
  result.feature_counts["lidar_intensity_edge_points"] = int(edges_by_kind.intensity.size());
  if (lidar_edges.size() < 50)
    return failed(result, "the cloud has almost no depth edges (" + std::to_string(lidar_edges.size()) +
                              "): the scene gives nothing to align");
  const EdgePyramid pyramid(image, camera);
  const ImageEdges& image_edges = pyramid.finest().edges;
  result.feature_counts["image_edge_pixels"] = int(image_edges.pixels.size());
  if (image_edges.pixels.size() < 200) return failed(result, "the image has almost no edges");
  clock.lap("features");

  // 3. First estimate: candidate poses from searches scored by edge alignment.
  progress("search", 0.0);
  FirstEstimateOptions search;
  search.initial = options.initial;
  search.initial_radius_deg = options.initial_radius_deg;
  const SearchScorers scorers(image_edges, camera);
  const AlignmentScorer &middle = scorers.middle, &fine = scorers.fine;
  const std::vector<LineDirection> vanishing = vanishingDirections(vanishingSegments(image), camera);
  std::vector<RotationCandidate> candidates = findFirstEstimates(lidar_edges, vanishing, scorers, search);
  clock.lap("search");
  progress("match", 0.0);
  MatchedEvidence matched;
  if (options.matcher) matched = matchedEvidence(cloud, image, camera, *options.matcher);
  if (!matched.skipped_because.empty()) spdlog::debug("matching route skipped: {}", matched.skipped_because);
  std::erase_if(matched.candidates, [&](const RotationCandidate& c) { return !allowedByGuess(c.T_camera_lidar, search); });
  result.feature_counts["intensity_point_matches"] = int(matched.matches.size());
  result.statistics["matched_candidates"] = double(matched.candidates.size());
  clock.lap("match");
  if (candidates.empty() && matched.candidates.empty())
    return failed(result, "no rotation brings the LiDAR edges into the image");

  // 4. Verify: refine the best candidates in 6 DoF on one half of the edges and rank them by the alignment of
  // the other half. Refinement pulls any pose onto some edges; only a right pose also aligns edges it never saw.
  progress("verify", 0.0);
  const auto [fit_depth, held_out_depth] = splitByStructure(edges_by_kind.depth);
  const auto [fit_intensity, held_out_intensity] = splitByStructure(edges_by_kind.intensity);
  const std::vector<EdgeGroup> fit_groups{{&fit_depth, FeatureKind::DepthEdge},
                                          {&fit_intensity, FeatureKind::IntensityLine}};
  const EdgeCloud held_out_sample = subsampled(LidarEdges{held_out_depth, held_out_intensity}.all(), 3000);
  const EdgeCloud search_sample = subsampled(lidar_edges, 1500);
  // The search's best six and the matching route's best two: the route finds rotations the search ranks low.
  std::vector<RotationCandidate> to_verify(candidates.begin(), candidates.begin() + std::min<std::size_t>(candidates.size(), 6));
  to_verify.insert(to_verify.end(), matched.candidates.begin(),
                   matched.candidates.begin() + std::min<std::size_t>(matched.candidates.size(), 2));
  const std::size_t verify_count = to_verify.size();
  EdgeRefinementOptions refine;
  refine.optimiser.distribution_weights = options.distribution_weights;
  struct Verified {
    OptimisationResult refined;
    double score;
    double score_per_visible;
  };
  std::vector<Verified> verified;
  for (std::size_t i = 0; i < verify_count; ++i) {
    progress("verify", double(i) / verify_count);
    // Two more starts than the candidate itself (measured on 18 dense cases: 9 right instead of 7).
    const RotationCandidate located =
        searchCentreAndRotation(search_sample, scorers.coarse, {&middle, &fine, &fine}, to_verify[i], 0.5, 0.25, 2);
    OptimisationResult r = refineWithEdges(fit_groups, {}, pyramid, located.T_camera_lidar, refine);
    // Ranked by alignment over all held-out points, so that a pose showing a few lucky points does not win;
    // judged (below) per visible point, which is comparable across scenes and mountings. Ranked on the finest
    // maps: the middle maps' blur cannot tell decimetres of translation apart (measured: from the exact truth,
    // a candidate 12 cm away won on them).
    const double s = fine.score(held_out_sample, r.T_camera_lidar);
    const double visible = middle.visibleFraction(held_out_sample, r.T_camera_lidar);
    spdlog::debug("candidate {}: search score {:.4f}, held-out score {:.4f}, {} features", i, to_verify[i].score, s,
                  r.active);
    verified.push_back({std::move(r), s, visible > 0.02 ? s / visible : 0.0});
  }
  std::sort(verified.begin(), verified.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  clock.lap("verify");

  Verified& best = verified.front();
  // The final estimate uses every edge, from the verified pose; a second refinement from a start half a degree
  // and 3 cm away must reach the same answer, or the alignment has no single optimum to trust.
  const std::vector<EdgeGroup> all_edges{{&edges_by_kind.depth, FeatureKind::DepthEdge},
                                         {&edges_by_kind.intensity, FeatureKind::IntensityLine}};
  const Eigen::Isometry3d verified_pose = best.refined.T_camera_lidar;
  // The matches the verified pose agrees with join as intensity point factors (the paper's third feature type).
  const FactorSet points = agreeingPointFactors(matched.matches, camera, verified_pose, 4e-3 * camera.width());
  best.refined = refineWithEdges(all_edges, points, pyramid, verified_pose, refine);
  const Vector6d nudge = (Vector6d() << 0.005, -0.005, 0.005, 0.017, -0.017, 0.017).finished();  // 0.5 deg, 3 cm
  const OptimisationResult check =
      refineWithEdges(all_edges, points, pyramid, perturbLeft(verified_pose, nudge), refine);
  const double disagreement_deg =
      rotationAngleDeg(check.T_camera_lidar.rotation() * best.refined.T_camera_lidar.rotation().transpose());
  const double disagreement_m = (check.T_camera_lidar.translation() - best.refined.T_camera_lidar.translation()).norm();
  result.statistics["restart_disagreement_deg"] = disagreement_deg;
  result.statistics["restart_disagreement_m"] = disagreement_m;
  result.T_camera_lidar = best.refined.T_camera_lidar;
  result.statistics["alignment_score"] = best.score;
  result.statistics["alignment_per_visible_point"] = best.score_per_visible;
  // A distinct pose is another peak of the search: nearer ones are the same basin, less converged.
  const double distinct_deg = RotationSearchOptions{}.min_peak_separation_deg;
  double runner_up = 0.0;
  for (std::size_t i = 1; i < verified.size(); ++i) {
    const double angle = rotationAngleDeg(verified[i].refined.T_camera_lidar.rotation() *
                                          best.refined.T_camera_lidar.rotation().transpose());
    if (angle > distinct_deg) {
      runner_up = verified[i].score;
      result.statistics["runner_up_angle_deg"] = angle;
      break;
    }
  }
  result.statistics["runner_up_score"] = runner_up;
  result.statistics["peak_contrast"] = fine.peakContrast(held_out_sample, best.refined.T_camera_lidar);
  result.statistics["residual_rms_px"] = best.refined.rms_px;
  result.statistics["iterations"] = best.refined.iterations;
  for (const FeatureKind kind : best.refined.kinds) ++result.feature_counts[featureKindName(kind)];

  // 5. Uncertainty and warnings.
  // The Hessian's translation deviations are widened to what the alignment itself can tell apart.
  const Eigen::Vector3d slides = indistinguishableShifts(held_out_sample, fine, best.refined.T_camera_lidar);
  Vector6d widen = Vector6d::Ones();
  for (int k = 0; k < 3; ++k) {
    const double sd = std::sqrt(std::max(best.refined.covariance(3 + k, 3 + k), 1e-12));
    widen[3 + k] = std::max(1.0, slides[k] / sd);
    result.statistics[std::string("translation_slide_") + "xyz"[k] + "_m"] = slides[k];
  }
  result.covariance = widen.asDiagonal() * best.refined.covariance * widen.asDiagonal();
  result.warnings = weakDirectionWarnings(*result.covariance);
  if (diagnostics) {
    diagnostics->T_initial = (candidates.empty() ? matched.candidates : candidates).front().T_camera_lidar;
    diagnostics->feature_pixels.clear();
    for (const auto& l : best.refined.linearizations) diagnostics->feature_pixels.push_back(l.pixel);
    diagnostics->feature_kinds = best.refined.kinds;
    diagnostics->contributions = best.refined.analysis.contributions;
    diagnostics->weights = best.refined.analysis.weights;
  }

  // 6. Honesty: an alignment that is not clearly better than chance, or than another distinct pose, is a failure.
  // Over 26 simulated dense cases (seeds 6000-6005 with and without a guess, 7000-7017), right answers beat
  // the runner-up by 2.15-5.9 times and settled within 0.45 deg / 4 cm on restart; wrong ones mostly scored
  // within 2 times of a distinct pose or moved on restart. Alignment per visible point was 0.044-0.12 for right
  // answers; near misses (0.3-2 deg, 12-31 cm: a local optimum where rotation and translation errors cancel)
  // settled at 0.035-0.040 on seeds 7200-7211 and 7300-7305, one of them passing every other check.
  constexpr double kMinScore = 0.042, kMinMargin = 2.0, kMaxRestartDeg = 0.5, kMaxRestartM = 0.03;
  constexpr double kMaxSlideM = 0.1;  // success means within 10 cm
  if (best.score_per_visible < kMinScore)
    return failed(result, "no candidate aligns the LiDAR edges with the image edges (best alignment " +
                              std::to_string(best.score_per_visible) + " per visible edge point)");
  if (disagreement_deg > kMaxRestartDeg || disagreement_m > kMaxRestartM) {
    char reason[200];
    std::snprintf(reason, sizeof reason,
                  "refinement does not settle: a restart 0.5 deg and 3 cm away ends %.2f deg and %.1f cm from it",
                  disagreement_deg, 100 * disagreement_m);
    return failed(result, reason);
  }
  int loosest_axis = 0;
  if (slides.maxCoeff(&loosest_axis) > kMaxSlideM) {
    char reason[200];
    std::snprintf(reason, sizeof reason,
                  "the translation is not determined: the camera centre can move %.0f cm along its %c axis with "
                  "about the same alignment",
                  100 * slides[loosest_axis], "xyz"[loosest_axis]);
    return failed(result, reason);
  }
  if (runner_up > 0 && best.score < kMinMargin * runner_up)
    return failed(result, "two distinct poses align about equally well (scores " + std::to_string(best.score) +
                              " and " + std::to_string(runner_up) + "): the scene is ambiguous");
  result.ok = true;
  return result;
}

}  // namespace raves
