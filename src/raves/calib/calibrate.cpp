#include "raves/calib/calibrate.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "raves/calib/acceptance.hpp"
#include "raves/calib/candidate_ranking.hpp"
#include "raves/calib/feature_type_spread.hpp"
#include "raves/calib/final_estimate.hpp"
#include "raves/calib/matched_evidence.hpp"
#include "raves/calib/pair_evidence.hpp"
#include "raves/calib/rig_judges.hpp"
#include "raves/calib/translation_profile.hpp"
#include "raves/calib/uncertainty.hpp"
#include "raves/calib/verification.hpp"
#include "raves/features/sensor_origin.hpp"
#include "raves/core/opencv_bridge.hpp"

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

// Each list's candidates in turn, best first: every list's best, then every list's second, ... A pose already
// taken (the guess, which every search proposes) is taken once.
std::vector<RotationCandidate> interleaved(const std::vector<std::vector<RotationCandidate>>& lists) {
  std::vector<RotationCandidate> all;
  auto taken = [&](const RotationCandidate& c) {
    return std::any_of(all.begin(), all.end(), [&](const RotationCandidate& a) {
      return a.T_camera_lidar.matrix() == c.T_camera_lidar.matrix();
    });
  };
  for (std::size_t rank = 0;; ++rank) {
    bool any_left = false;
    for (const auto& candidates : lists) {
      if (rank >= candidates.size()) continue;
      any_left = true;
      if (!taken(candidates[rank])) all.push_back(candidates[rank]);
    }
    if (!any_left) return all;
  }
}

// Failures name the pair when there are several.
std::string pairPrefix(std::size_t i, std::size_t count) {
  return count > 1 ? "pair " + std::to_string(i + 1) + ": " : "";
}

// Every pair's searches, each pair's best first. On a spinning sweep the search runs twice, scoring its ring edges
// (those that judge an alignment) and every edge: plane intersections mislead on sparse VLP-16 sweeps and help on
// HDL-64 ones (measured from a guess on 21 real pairs: ring edges alone gave LCE-Calib 8 of 9 instead of 5 and lost
// KITTI 000000 and 000002; both searches gave 10 of 21 instead of 7).
std::vector<std::vector<RotationCandidate>> searchEveryPair(const std::vector<std::unique_ptr<PairEvidence>>& evidence,
                                                            const FirstEstimateOptions& search,
                                                            const std::function<void(double)>& progress) {
  std::vector<std::vector<RotationCandidate>> per_search;
  for (std::size_t i = 0; i < evidence.size(); ++i) {
    progress(double(i) / double(evidence.size()));
    const PairEvidence& e = *evidence[i];
    per_search.push_back(findFirstEstimates(e.edges_by_kind.scoring(), e.vanishing, e.scorers, search));
    if (e.edges_by_kind.ring.size() > 0)
      per_search.push_back(findFirstEstimates(e.lidar_edges, e.vanishing, e.scorers, search));
  }
  return per_search;
}

// The matching route on every pair, its candidates kept where the guess allows them or, with no guess, with the
// camera within 3 m of the LiDAR: PnP on wrong matches can put it metres away (13 and 48 m on a simulated local
// map), where no rig mounts one and nothing else looks; such a pose would also be what a failure reports.
std::vector<MatchedEvidence> matchEveryPair(const std::vector<std::unique_ptr<PairEvidence>>& evidence,
                                            const std::vector<CalibrationPair>& pairs, const CameraModel& camera,
                                            const Matcher& matcher, const FirstEstimateOptions& search) {
  constexpr double kMaxMatchedCentreM = 3.0;
  auto plausible = [&](const RotationCandidate& c) {
    return search.initial ? allowedByGuess(c.T_camera_lidar, search, kUnverifiedGuessSlack)
                          : c.T_camera_lidar.inverse().translation().norm() <= kMaxMatchedCentreM;
  };
  std::vector<MatchedEvidence> matched(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    matched[i] = matchedEvidence(evidence[i]->cloud, *pairs[i].image, camera, matcher);
    if (!matched[i].skipped_because.empty())
      spdlog::debug("{}matching route skipped: {}", pairPrefix(i, pairs.size()), matched[i].skipped_because);
    std::erase_if(matched[i].candidates, [&](const RotationCandidate& c) { return !plausible(c); });
  }
  return matched;
}

// The candidates proposed in the basin of `verified` (rotations within `distinct_deg`), as proposed, best first.
std::vector<Eigen::Isometry3d> proposalsOfBasin(const std::vector<RotationCandidate>& proposed,
                                                const Eigen::Isometry3d& verified, double distinct_deg) {
  constexpr std::size_t kMostProposals = 2;
  std::vector<Eigen::Isometry3d> starts;
  for (const RotationCandidate& c : proposed)
    if (starts.size() < kMostProposals &&
        rotationAngleDeg(c.T_camera_lidar.rotation() * verified.rotation().transpose()) <= distinct_deg)
      starts.push_back(c.T_camera_lidar);
  return starts;
}

// How the winner (verified.front()) stands apart from the other verified poses. Where guided matching confirmed
// the winner from both starts (`guided_judge` given) it judges the rivals too: a basin whose edges keep the winner
// from standing apart is no rival when guided matching from it confirms no pose outside the winner's basin (on 13
// photo-like simulated local maps it confirmed none of 113 verified poses 5-180 deg off the truth; from 17 within
// 5 deg it confirmed 11 within 0.3 deg / 6 cm of it, and one 2.4 deg off, which the edges now reject). The best
// few rival basins are tried; any left untried keeps the winner from standing apart.
Distinctness winnerDistinctness(const std::vector<VerifiedPose>& verified, const RankingOptions& ranking,
                                const FinalEstimator* guided_judge, std::map<std::string, double>& statistics) {
  const VerifiedPose& best = verified.front();
  std::vector<JudgedPose> others;
  for (std::size_t i = 1; i < verified.size(); ++i) others.push_back(judged(verified[i]));
  const Distinctness distinctness = judgeDistinctness(judged(best), others, ranking);
  constexpr std::size_t kMaxRivalsTried = 4;
  const std::vector<std::size_t> rivals = edgeRivals(judged(best), others, ranking);  // indices into `others`
  if (distinctness.distinct || !guided_judge || rivals.size() > kMaxRivalsTried) return distinctness;
  const Eigen::Matrix3d R_best = best.refined.T_camera_lidar.rotation();
  int ruled_out = 0;
  for (const std::size_t i : rivals) {
    const Eigen::Isometry3d& rival = verified[i + 1].refined.T_camera_lidar;
    const auto guided = guided_judge->guidedFrom(rival);
    if (guided) {
      const double confirmed_deg = rotationAngleDeg(guided->T_camera_lidar.rotation() * R_best.transpose());
      spdlog::debug("rival basin {:.1f} deg from the winner: guided matching confirmed a pose {:.1f} deg from it on {} "
                    "matches", rotationAngleDeg(rival.rotation() * R_best.transpose()), confirmed_deg,
                    guided->points.points.size());
      if (confirmed_deg > ranking.distinct_deg) continue;
    }
    std::erase_if(others, [&](const JudgedPose& p) {
      return rotationAngleDeg(p.R_camera_lidar * rival.rotation().transpose()) <= ranking.distinct_deg;
    });
    ++ruled_out;
  }
  statistics["rival_basins_ruled_out_by_matches"] = ruled_out;
  return judgeDistinctness(judged(best), others, ranking);
}

// The pipeline on the images as given.
CalibrationResult calibrateAsGiven(const std::vector<CalibrationPair>& pairs, const CameraModel& camera,
                                   const CalibrationOptions& options, CalibrationDiagnostics* diagnostics) {
  CalibrationResult result;
  StageClock clock(result);
  auto progress = [&](const std::string& stage, double fraction) {
    if (options.progress) options.progress(stage, fraction);
  };
  if (pairs.empty()) return failed(result, "no (cloud, image) pair to calibrate on");
  result.statistics["pair_count"] = double(pairs.size());

  // 1. Pre-processing.
  progress("preprocess", 0.0);
  std::vector<PointCloud> clouds;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    clouds.push_back(rangeFiltered(*pairs[i].cloud, options.min_range_m, options.max_range_m));
    if (clouds.back().size() < 500)
      return failed(result, pairPrefix(i, pairs.size()) + "too few valid points in the cloud (" +
                                std::to_string(clouds.back().size()) + ")");
  }
  clock.lap("preprocess");

  // 2. Features: LiDAR edges and image edges, and what the search and verification score them with.
  progress("features", 0.0);
  std::vector<std::unique_ptr<PairEvidence>> evidence;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const PairEvidence& e =
        *evidence.emplace_back(std::make_unique<PairEvidence>(std::move(clouds[i]), *pairs[i].image, camera));
    result.feature_counts["lidar_depth_edge_points"] += int(e.edges_by_kind.depth.size());
    result.feature_counts["lidar_ring_edge_points"] += int(e.edges_by_kind.ring.size());
    result.feature_counts["lidar_intensity_edge_points"] += int(e.edges_by_kind.intensity.size());
    result.feature_counts["image_edge_pixels"] += int(e.pyramid.finest().edges.pixels.size());
    if (e.lidar_edges.size() < 50)
      return failed(result, pairPrefix(i, pairs.size()) + "the cloud has almost no depth edges (" +
                                std::to_string(e.lidar_edges.size()) + "): the scene gives nothing to align");
    if (e.pyramid.finest().edges.pixels.size() < 200)
      return failed(result, pairPrefix(i, pairs.size()) + "the image has almost no edges");
  }
  clock.lap("features");

  // 3. First estimate: candidate poses from each pair's searches scored by edge alignment, and from the matching
  // route.
  progress("search", 0.0);
  FirstEstimateOptions search;
  search.initial = options.initial;
  search.initial_radius_deg = options.initial_radius_deg;
  search.initial_trust_m = options.initial_trust_m;
  search.initial_centre_radius_m = std::min(search.initial_centre_radius_m, options.initial_trust_m);
  const std::vector<std::vector<RotationCandidate>> per_search =
      searchEveryPair(evidence, search, [&](double done) { progress("search", done); });
  const std::vector<RotationCandidate> candidates = interleaved(per_search);
  clock.lap("search");
  progress("match", 0.0);
  std::vector<MatchedEvidence> matched(pairs.size());
  std::vector<std::vector<RotationCandidate>> matched_per_pair;
  if (options.matcher) {
    matched = matchEveryPair(evidence, pairs, camera, *options.matcher, search);
    for (const MatchedEvidence& m : matched) {
      result.feature_counts["intensity_point_matches"] += int(m.matches.size());
      matched_per_pair.push_back(m.candidates);
    }
  }
  const std::vector<RotationCandidate> matched_candidates = interleaved(matched_per_pair);
  result.statistics["matched_candidates"] = double(matched_candidates.size());
  clock.lap("match");
  // A search that found nothing to trust says where it looked: with no guess, camera centres near the LiDAR
  // (simulated dense scans, no guess: cameras 0.7 and 1.0 m from the LiDAR found, 1.25 m in one scene of two, 1.6
  // m in neither; from a guess 10 deg and 37 cm off, 1.6 m in both).
  auto notFound = [&](std::string reason) {
    if (!options.initial) reason += "; with no --initial the camera is looked for within about 1 m of the LiDAR";
    return failed(result, std::move(reason));
  };
  if (candidates.empty() && matched_candidates.empty())
    return notFound("no rotation brings the LiDAR edges into the image");

  // What the verification and the final estimate fit, and what judges a pose: every pair's share.
  std::vector<PairEdges> fit_edges, all_edges;
  std::vector<const ImageU8*> images;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    fit_edges.push_back(evidence[i]->fitEdges());
    all_edges.push_back(evidence[i]->allEdges());
    images.push_back(pairs[i].image);
  }
  const RigJudges judges(evidence, images, camera);

  // 4. Verify.
  progress("verify", 0.0);
  const std::vector<RotationCandidate> to_verify =
      candidatesToVerify(candidates, matched_candidates, pairs.size(), per_search.size() / pairs.size(), judges);
  const VerificationRefinements refinements = verificationRefinements(options.distribution_weights);
  const EdgeRefinementOptions& refine = refinements.coarse_to_fine;
  // A distinct pose is another peak of the search: nearer ones are the same basin, less converged.
  const RankingOptions ranking{judges.informed, RotationSearchOptions{}.min_peak_separation_deg};
  std::vector<VerifiedPose> verified = verifyCandidates(to_verify, fit_edges, judges, refinements, ranking, search,
                                                        [&](double done) { progress("verify", done); });
  if (verified.empty())
    return failed(result, "every candidate refined to a pose farther from the initial guess than it is trusted");
  clock.lap("verify");

  VerifiedPose& best = verified.front();
  std::vector<GuidedPair> guided_pairs;
  for (std::size_t i = 0; i < pairs.size(); ++i) guided_pairs.push_back({&evidence[i]->cloud, pairs[i].image});
  const FinalEstimator estimator(std::move(guided_pairs), matched, all_edges, judges, camera, refinements,
                                 options.guided_matching);
  progress("refine", 0.0);
  const Eigen::Isometry3d verified_pose = best.refined.T_camera_lidar;
  // The same estimate from a start half a degree and 3 cm away must reach the same answer, or the alignment has
  // no single optimum to trust. Guided matching is repeated from there; without it (or when it confirms nothing
  // from there) the edges are refined coarse to fine, since at full resolution alone they would not walk that
  // far. (Refined coarse to fine from nudged guided poses instead, right answers on 5 of 30 dense simulated scenes
  // ended 3.4-6.8 cm or 0.4-1.3 deg away: the coarse levels' bias.) The repeat counts only where the estimate was
  // guided.
  const Vector6d nudge = (Vector6d() << 0.005, -0.005, 0.005, 0.017, -0.017, 0.017).finished();  // 0.5 deg, 3 cm
  // Guided matching is begun from the verified pose and from where the search proposed that pose's rotation: on
  // weakly structured dense scans the verification lets the camera centre slide along the optical axis (0.5-0.75
  // deg but 36-44 cm off where proposed, 0.7-2.9 deg and 78-174 cm off once verified), and from the proposal guided
  // matching pins it (7.5-13 cm off). Of the poses it confirms, the held-out edges pick.
  std::vector<Eigen::Isometry3d> guided_starts{verified_pose};
  if (options.guided_matching)
    for (const Eigen::Isometry3d& start : proposalsOfBasin(to_verify, verified_pose, ranking.distinct_deg))
      guided_starts.push_back(start);
  // The verified pose's repeat runs beside the estimates, as before; another start's only once that start is
  // chosen (each guided run takes seconds).
  std::vector<std::optional<FinalEstimate>> guided(guided_starts.size());
  std::optional<FinalEstimate> repeated;
  auto repeatFrom = [&](const Eigen::Isometry3d& start) {
    return estimator.guidedEstimate(perturbLeft(start, nudge), verified_pose);
  };
  if (options.guided_matching)
    tbb::parallel_for(std::size_t(0), guided_starts.size() + 1, [&](std::size_t k) {
      if (k < guided_starts.size()) guided[k] = estimator.guidedEstimate(guided_starts[k], verified_pose);
      else repeated = repeatFrom(verified_pose);
    });
  std::optional<std::size_t> chosen;
  double chosen_score = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < guided.size(); ++k) {
    if (!guided[k]) continue;
    const double score = combinedScore(judges.held_out_fine, guided[k]->refined.T_camera_lidar);
    if (score > chosen_score) {
      chosen = k;
      chosen_score = score;
    }
  }
  FinalEstimate final_estimate =
      chosen ? std::move(*guided[*chosen]) : estimator.edgeEstimate(verified_pose, refinements.of(best.fine_only));
  if (!chosen) repeated.reset();
  else if (*chosen > 0) repeated = repeatFrom(guided_starts[*chosen]);
  const FactorSet& points = final_estimate.points;
  best.refined = final_estimate.refined;
  if (final_estimate.guided) {
    result.feature_counts["guided_point_matches"] = int(final_estimate.guided->points.points.size());
    result.statistics["guided_matching_rounds"] = final_estimate.guided->rounds;
  }
  result.statistics["verified_fine_only"] = best.fine_only;
  result.statistics["verified_from_centre_sweep"] = best.from_centre_sweep;
  const bool guided_repeated = repeated && repeated->guided;
  const OptimisationResult check =
      guided_repeated ? repeated->refined
                      : refineWithEdges(all_edges, points, perturbLeft(final_estimate.start, nudge), refine);
  // Where the restart ended, per axis ([rotation rad, translation m], as the covariance): as far as the answer is
  // known to repeat, whatever the Hessian says.
  const Eigen::Matrix3d restart_turn =
      check.T_camera_lidar.rotation() * best.refined.T_camera_lidar.rotation().transpose();
  const Eigen::Vector3d restart_move = check.T_camera_lidar.translation() - best.refined.T_camera_lidar.translation();
  const Vector6d restart_shift = (Vector6d() << logSO3(restart_turn), restart_move).finished();
  const double disagreement_deg = rotationAngleDeg(restart_turn);
  const double disagreement_m = restart_shift.tail<3>().norm();
  clock.lap("refine");
  result.statistics["restart_disagreement_deg"] = disagreement_deg;
  result.statistics["restart_disagreement_m"] = disagreement_m;
  result.T_camera_lidar = best.refined.T_camera_lidar;
  result.statistics["alignment_score"] = best.score;
  result.statistics["alignment_per_visible_point"] = best.score_per_visible;
  const Distinctness distinctness =
      winnerDistinctness(verified, ranking, guided_repeated ? &estimator : nullptr, result.statistics);
  result.statistics["runner_up_score"] = distinctness.runner_up_edge_score;
  if (distinctness.runner_up_edge_score > 0)
    result.statistics["runner_up_angle_deg"] = distinctness.runner_up_angle_deg;
  if (judges.informed) {
    result.statistics["intensity_information_bits"] = best.information;
    result.statistics["runner_up_information_bits"] = distinctness.runner_up_information;
  }
  result.statistics["peak_contrast"] = combinedPeakContrast(judges.held_out_fine, best.refined.T_camera_lidar);
  if (pairs.size() > 1)
    for (std::size_t i = 0; i < pairs.size(); ++i)
      result.statistics["alignment_score_pair" + std::to_string(i + 1)] =
          combinedScore({judges.held_out_fine[i]}, best.refined.T_camera_lidar);
  result.statistics["residual_rms_px"] = best.refined.rms_px;
  result.statistics["iterations"] = best.refined.iterations;
  for (const FeatureKind kind : best.refined.kinds) ++result.feature_counts[featureKindName(kind)];

  // 5. Uncertainty and warnings.
  // The Hessian's deviations are widened to what the alignment itself can tell apart (translation), to how far
  // the feature types disagree and to how far the restart ended (both).
  Eigen::Vector3d slides = indistinguishableShifts(judges.held_out_fine, best.refined.T_camera_lidar);
  // Point matches pin the centre too: it can move no farther than both kinds of evidence allow. Guided matches are
  // as precise as guided matching's inlier threshold (sub-pixel peaks: 0.67-1.12 px RMS on dense simulated scans).
  const double matched_px = final_estimate.guided ? final_estimate.guided->inlier_px : estimator.agreeingPx();
  if (!points.points.empty())
    slides = slides.cwiseMin(indistinguishableShifts(points, camera, best.refined.T_camera_lidar, matched_px));
  // Guided matches anchor the translation one edge type alone would leave to slide (on a dense simulated scene,
  // from a right answer 0.8 cm off the truth, one edge type refined alone moved the camera centre 22 cm).
  const std::optional<Vector6d> type_spread =
      featureTypeSpread(all_edges, best.refined.T_camera_lidar, refine, final_estimate.guided ? points : FactorSet{});
  const Vector6d spread = type_spread.value_or(Vector6d::Zero());
  for (int k = 0; k < 3; ++k) {
    result.statistics[std::string("translation_slide_") + "xyz"[k] + "_m"] = slides[k];
    result.statistics[std::string("feature_type_spread_r") + "xyz"[k] + "_deg"] = spread[k] * kRadToDeg;
    result.statistics[std::string("feature_type_spread_t") + "xyz"[k] + "_m"] = spread[3 + k];
  }
  result.covariance = widenedCovariance(best.refined.covariance, spread.cwiseMax(restart_shift.cwiseAbs()), slides);
  result.warnings = weakDirectionWarnings(*result.covariance);
  // The guess is judged as the answer is: an answer aligning the held-out edges worse than the guess did is the
  // search's word against the user's, and the user should hear of it.
  if (options.initial) {
    const double guess_score = combinedScore(judges.held_out_fine, *options.initial);
    result.statistics["initial_alignment_score"] = guess_score;
    if (best.score < guess_score)
      result.warnings.push_back(fmt::format("the result aligns the edges worse than the initial guess does ({:.4f} "
                                            "against {:.4f}): check the guess, or calibrate with more scenes",
                                            best.score, guess_score));
  }
  clock.lap("uncertainty");
  if (diagnostics) {
    diagnostics->T_initial = (candidates.empty() ? matched_candidates : candidates).front().T_camera_lidar;
    diagnostics->feature_pixels.clear();
    for (const auto& l : best.refined.linearizations) diagnostics->feature_pixels.push_back(l.pixel);
    diagnostics->feature_kinds = best.refined.kinds;
    diagnostics->feature_pairs = best.refined.pairs;
    diagnostics->contributions = best.refined.analysis.contributions;
    diagnostics->weights = best.refined.analysis.weights;
  }

  // 6. Honesty.
  AnswerEvidence answer;
  answer.within_guess = allowedByGuess(best.refined.T_camera_lidar, search);
  answer.score_per_visible = best.score_per_visible;
  answer.guided_repeated = guided_repeated;
  answer.restart_deg = disagreement_deg;
  answer.restart_m = disagreement_m;
  answer.slides = slides;
  answer.type_spread = type_spread;
  answer.distinctness = distinctness;
  answer.scores =
      judges.informed ? fmt::format("edge scores {:.4f} and {:.4f}, information {:.3f} and {:.3f} bits", best.score,
                             distinctness.runner_up_edge_score, best.information, distinctness.runner_up_information)
               : fmt::format("scores {:.4f} and {:.4f}", best.score, distinctness.runner_up_edge_score);
  if (const std::optional<Refusal> refused = refusal(answer))
    return refused->nothing_aligns ? notFound(refused->reason) : failed(result, refused->reason);
  result.ok = true;
  return result;
}

// The pipeline on images no wider than the working width.
CalibrationResult calibrateAtWorkingSize(const std::vector<CalibrationPair>& pairs, const CameraModel& camera,
                                         const CalibrationOptions& options, CalibrationDiagnostics* diagnostics) {
  if (camera.width() <= options.max_working_width_px) return calibrateAsGiven(pairs, camera, options, diagnostics);
  const double scale = double(options.max_working_width_px) / camera.width();
  const std::unique_ptr<CameraModel> working_camera = camera.scaled(scale);
  std::vector<ImageU8> working_images;
  working_images.reserve(pairs.size());
  for (const auto& pair : pairs) {
    cv::Mat resized;
    cv::resize(asMat(*pair.image), resized, cv::Size(working_camera->width(), working_camera->height()), 0, 0,
               cv::INTER_AREA);
    working_images.push_back(fromMat<std::uint8_t>(resized));
  }
  std::vector<CalibrationPair> working_pairs;
  for (std::size_t i = 0; i < pairs.size(); ++i) working_pairs.push_back({pairs[i].cloud, &working_images[i]});
  CalibrationResult result = calibrateAsGiven(working_pairs, *working_camera, options, diagnostics);
  // Pixels back to the caller's image (pixel centres at integer coordinates).
  result.statistics["working_scale"] = scale;
  if (result.statistics.count("residual_rms_px")) result.statistics["residual_rms_px"] /= scale;
  if (diagnostics)
    for (auto& pixel : diagnostics->feature_pixels) pixel = (pixel.array() + 0.5) / scale - 0.5;
  return result;
}

}  // namespace

CalibrationResult calibrate(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                            const CalibrationOptions& options, CalibrationDiagnostics* diagnostics) {
  return calibrate({CalibrationPair{&cloud, &image}}, camera, options, diagnostics);
}

CalibrationResult calibrate(const std::vector<CalibrationPair>& pairs, const CameraModel& camera,
                            const CalibrationOptions& options, CalibrationDiagnostics* diagnostics) {
  // Clouds stored in another frame (a vehicle's) are calibrated from the LiDAR, as given or found from the first
  // pair whose rings show a spinning LiDAR away from the origin, and the result is given in the clouds' frame.
  std::optional<Eigen::Vector3d> origin = options.lidar_position;
  const bool found = !origin;
  for (std::size_t i = 0; i < pairs.size() && !origin; ++i) origin = offsetSpinningOrigin(*pairs[i].cloud);
  if (!origin || origin->isZero()) return calibrateAtWorkingSize(pairs, camera, options, diagnostics);
  Eigen::Isometry3d sensor_in_cloud = Eigen::Isometry3d::Identity();
  sensor_in_cloud.translation() = *origin;
  std::vector<PointCloud> centred(pairs.size());
  std::vector<CalibrationPair> centred_pairs;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    centred[i] = *pairs[i].cloud;
    translate(centred[i], -*origin);
    centred_pairs.push_back({&centred[i], pairs[i].image});
  }
  CalibrationOptions centred_options = options;
  if (options.initial) centred_options.initial = *options.initial * sensor_in_cloud;
  CalibrationResult result = calibrateAtWorkingSize(centred_pairs, camera, centred_options, diagnostics);
  // A left perturbation of the camera pose is the same in either frame: the covariance stands as it is.
  result.T_camera_lidar = result.T_camera_lidar * sensor_in_cloud.inverse();
  if (diagnostics) diagnostics->T_initial = diagnostics->T_initial * sensor_in_cloud.inverse();
  for (int k = 0; k < 3; ++k) result.statistics[std::string("lidar_origin_") + "xyz"[k] + "_m"] = (*origin)[k];
  if (found)
    result.warnings.push_back(fmt::format(
        "the cloud's frame is not the LiDAR's: its rings meet {:.2f} m from the origin, at [{:.2f} {:.2f} {:.2f}] m "
        "(a vehicle frame?); calibrated from there, reported in the cloud's frame (--lidar-position sets it)",
        origin->norm(), origin->x(), origin->y(), origin->z()));
  return result;
}

}  // namespace raves
