#include "raves/calib/calibrate.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "raves/calib/candidate_ranking.hpp"
#include "raves/calib/centre_sweep.hpp"
#include "raves/calib/feature_type_spread.hpp"
#include "raves/calib/intensity_information.hpp"
#include "raves/calib/matched_evidence.hpp"
#include "raves/calib/pair_evidence.hpp"
#include "raves/calib/translation_profile.hpp"
#include "raves/calib/uncertainty.hpp"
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

// The pipeline on the images as given.
CalibrationResult calibrateAsGiven(const std::vector<CalibrationPair>& pairs, const CameraModel& camera,
                                   const CalibrationOptions& options, CalibrationDiagnostics* diagnostics) {
  CalibrationResult result;
  StageClock clock(result);
  auto progress = [&](const std::string& stage, double fraction) {
    if (options.progress) options.progress(stage, fraction);
  };
  if (pairs.empty()) return failed(result, "no (cloud, image) pair to calibrate on");
  // Failures name the pair when there are several.
  auto pairLabel = [&](std::size_t i) { return pairs.size() > 1 ? "pair " + std::to_string(i + 1) + ": " : ""; };
  result.statistics["pair_count"] = double(pairs.size());

  // 1. Pre-processing.
  progress("preprocess", 0.0);
  std::vector<PointCloud> clouds;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    clouds.push_back(rangeFiltered(*pairs[i].cloud, options.min_range_m, options.max_range_m));
    if (clouds.back().size() < 500)
      return failed(result, pairLabel(i) + "too few valid points in the cloud (" +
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
      return failed(result, pairLabel(i) + "the cloud has almost no depth edges (" +
                                std::to_string(e.lidar_edges.size()) + "): the scene gives nothing to align");
    if (e.pyramid.finest().edges.pixels.size() < 200)
      return failed(result, pairLabel(i) + "the image has almost no edges");
  }
  clock.lap("features");

  // 3. First estimate: candidate poses from each pair's searches scored by edge alignment.
  progress("search", 0.0);
  FirstEstimateOptions search;
  search.initial = options.initial;
  search.initial_radius_deg = options.initial_radius_deg;
  // On a spinning sweep the search runs twice, scoring its ring edges (those that judge an alignment) and every
  // edge: plane intersections mislead on sparse VLP-16 sweeps and help on HDL-64 ones (measured from a guess on
  // 21 real pairs: ring edges alone gave LCE-Calib 8 of 9 instead of 5 and lost KITTI 000000 and 000002; both
  // searches gave 10 of 21 instead of 7).
  std::vector<std::vector<RotationCandidate>> per_search;
  for (std::size_t i = 0; i < evidence.size(); ++i) {
    progress("search", double(i) / evidence.size());
    const PairEvidence& e = *evidence[i];
    per_search.push_back(findFirstEstimates(e.edges_by_kind.scoring(), e.vanishing, e.scorers, search));
    if (e.edges_by_kind.ring.size() > 0)
      per_search.push_back(findFirstEstimates(e.lidar_edges, e.vanishing, e.scorers, search));
  }
  std::vector<RotationCandidate> candidates = interleaved(per_search);
  clock.lap("search");
  progress("match", 0.0);
  std::vector<MatchedEvidence> matched(pairs.size());
  std::vector<std::vector<RotationCandidate>> matched_per_pair;
  // With no guess, PnP on wrong matches can put the camera metres from the LiDAR (13 and 48 m on a simulated
  // local map), where no rig mounts one and nothing else looks; such a pose would also be what a failure reports.
  constexpr double kMaxMatchedCentreM = 3.0;
  auto plausible = [&](const RotationCandidate& c) {
    return options.initial ? allowedByGuess(c.T_camera_lidar, search)
                           : c.T_camera_lidar.inverse().translation().norm() <= kMaxMatchedCentreM;
  };
  for (std::size_t i = 0; i < pairs.size() && options.matcher; ++i) {
    matched[i] = matchedEvidence(evidence[i]->cloud, *pairs[i].image, camera, *options.matcher);
    if (!matched[i].skipped_because.empty())
      spdlog::debug("{}matching route skipped: {}", pairLabel(i), matched[i].skipped_because);
    std::erase_if(matched[i].candidates, [&](const RotationCandidate& c) { return !plausible(c); });
    result.feature_counts["intensity_point_matches"] += int(matched[i].matches.size());
    matched_per_pair.push_back(matched[i].candidates);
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

  // What the verification and the final estimate score and fit: every pair's share.
  std::vector<PairEdges> fit_edges, all_edges;
  std::vector<ScoredEdges> search_coarse, search_middle, search_fine, held_out_middle, held_out_fine;
  for (const auto& e : evidence) {
    fit_edges.push_back(e->fitEdges());
    all_edges.push_back(e->allEdges());
    search_coarse.push_back({&e->search_sample, &e->scorers.coarse});
    search_middle.push_back({&e->search_sample, &e->scorers.middle});
    search_fine.push_back({&e->search_sample, &e->scorers.fine});
    held_out_middle.push_back({&e->held_out_sample, &e->scorers.middle});
    held_out_fine.push_back({&e->held_out_sample, &e->scorers.fine});
  }

  // 4. Verify: refine the best candidates in 6 DoF on one half of the edges and rank them by the alignment of
  // the other half. Refinement pulls any pose onto some edges; only a right pose also aligns edges it never saw.
  progress("verify", 0.0);
  // The searches' best six (at least two per pair) per search of a pair, and the matching route's best two per
  // pair, each verified on all pairs together: the route finds rotations the search ranks low.
  const std::size_t searches_per_pair = per_search.size() / pairs.size();
  const std::size_t search_count =
      std::min<std::size_t>(candidates.size(), std::max<std::size_t>(6, 2 * pairs.size()) * searches_per_pair);
  std::vector<RotationCandidate> to_verify(candidates.begin(), candidates.begin() + search_count);
  to_verify.insert(to_verify.end(), matched_candidates.begin(),
                   matched_candidates.begin() + std::min(matched_candidates.size(), 2 * pairs.size()));
  // The intensities' mutual information with the grey image, the second judge, where every pair has intensity.
  std::vector<IntensityInformation> information;
  for (std::size_t i = 0; i < pairs.size(); ++i) information.emplace_back(evidence[i]->cloud, *pairs[i].image, camera);
  const bool informed = std::all_of(information.begin(), information.end(),
                                    [](const IntensityInformation& i) { return i.usable(); });
  auto informationBits = [&](const Eigen::Isometry3d& T) {
    double sum = 0.0;
    for (const IntensityInformation& i : information) sum += i.bits(T).value_or(0.0);
    return sum / double(information.size());
  };
  // The search's candidates it agrees with best join those verified: on simulated local maps of spinning LiDARs
  // the edges ranked a candidate 1-9 deg from the truth 7th-60th, where its information ranked it first to third.
  constexpr std::size_t kInformationProposals = 2;
  if (informed && candidates.size() > search_count) {
    std::vector<std::pair<double, std::size_t>> by_information;
    for (std::size_t i = search_count; i < candidates.size(); ++i)
      by_information.push_back({informationBits(candidates[i].T_camera_lidar), i});
    const std::size_t proposed = std::min(kInformationProposals, by_information.size());
    std::partial_sort(by_information.begin(), by_information.begin() + proposed, by_information.end(),
                      std::greater<>());
    for (std::size_t k = 0; k < proposed; ++k) to_verify.push_back(candidates[by_information[k].second]);
  }
  const std::size_t verify_count = to_verify.size();
  EdgeRefinementOptions refine;
  refine.optimiser.distribution_weights = options.distribution_weights;
  EdgeRefinementOptions fine_only = refine;
  fine_only.start_level = 0;
  struct Verified {
    OptimisationResult refined;
    const EdgeRefinementOptions* options;
    double score;
    double score_per_visible;
    double information = 0.0;  // bits; 0 where the clouds have no intensity
    bool from_centre_sweep = false;
  };
  // Ranked by alignment over all held-out points, so that a pose showing a few lucky points does not win; judged
  // (below) per visible point, which is comparable across scenes and mountings. Ranked on the finest maps: the
  // middle maps' blur cannot tell decimetres of translation apart (measured: from the exact truth, a candidate
  // 12 cm away won on them).
  auto verify = [&](const Eigen::Isometry3d& start, const EdgeRefinementOptions& how) {
    OptimisationResult r = refineWithEdges(fit_edges, {}, start, how);
    const double s = combinedScore(held_out_fine, r.T_camera_lidar);
    const double visible = combinedVisibleFraction(held_out_middle, r.T_camera_lidar);
    const double bits = informed ? informationBits(r.T_camera_lidar) : 0.0;
    return Verified{std::move(r), &how, s, visible > 0.02 ? s / visible : 0.0, bits};
  };
  // A distinct pose is another peak of the search: nearer ones are the same basin, less converged.
  const RankingOptions ranking{informed, RotationSearchOptions{}.min_peak_separation_deg};
  auto judged = [](const Verified& v) {
    return JudgedPose{v.refined.T_camera_lidar.rotation(), v.score, v.information};
  };
  auto rank = [&](std::vector<Verified>& list) {
    std::vector<JudgedPose> poses;
    for (const Verified& v : list) poses.push_back(judged(v));
    std::vector<Verified> ordered;
    for (const std::size_t i : rankJudgedPoses(poses, ranking)) ordered.push_back(std::move(list[i]));
    list = std::move(ordered);
  };
  // Refinement may carry a candidate the guess allowed out of its trust: such a pose contradicts the guess.
  auto dropBeyondGuess = [&](std::vector<Verified>& list) {
    std::erase_if(list, [&](const Verified& v) { return !allowedByGuess(v.refined.T_camera_lidar, search); });
  };
  std::vector<Verified> verified;
  for (std::size_t i = 0; i < verify_count; ++i) {
    progress("verify", double(i) / verify_count);
    // Two more starts than the candidate itself (measured on 18 dense cases: 9 right instead of 7).
    const RotationCandidate located = searchCentreAndRotation(search_coarse, {search_middle, search_fine, search_fine},
                                                              to_verify[i], 0.5, 0.25, 2);
    // Refined coarse to fine and at full resolution only, both verified: the coarse levels give the basin but
    // also their own bias (from the exact truth of simulated scenes they walked 0.9-4.4 deg away on 3 of 8);
    // with both, 10 of 18 dense cases were right instead of 9, and 8 of 21 real pairs from a guess instead of 5.
    for (const EdgeRefinementOptions* how : {&refine, &fine_only}) {
      verified.push_back(verify(located.T_camera_lidar, *how));
      spdlog::debug("candidate {}{}: search score {:.4f}, held-out score {:.4f}, {:.3f} bits, {} features", i,
                    how == &fine_only ? " (fine only)" : "", to_verify[i].score, verified.back().score,
                    verified.back().information, verified.back().refined.active);
    }
  }
  dropBeyondGuess(verified);
  if (verified.empty())
    return failed(result, "every candidate refined to a pose farther from the initial guess than it is trusted");
  rank(verified);
  // The winner's camera centre swept, the rotation re-fitted at each: the best few are verified alike (measured
  // on 18 dense cases: 11 right instead of 10, 9 accepted instead of 7; a room 2.6 deg / 31 cm off ended 0.03 deg
  // / 0.2 cm off).
  for (const RotationCandidate& swept :
       sweepCentres(search_coarse, search_middle, search_fine, verified.front().refined.T_camera_lidar)) {
    verified.push_back(verify(swept.T_camera_lidar, fine_only));
    verified.back().from_centre_sweep = true;
  }
  dropBeyondGuess(verified);
  rank(verified);
  clock.lap("verify");

  Verified& best = verified.front();
  // The final estimate uses every edge, from the verified pose, refined as that pose was. Where the clouds are
  // dense enough (accumulations, local maps), guided matching first moves the pose and the refinement runs at full
  // resolution only: the edges converge from within about 0.3 deg of the truth (measured on simulated dense
  // scans), the PnP pose is there, and the coarse levels would only add their bias. The matches the pose agrees
  // with join as intensity point factors (the paper's third feature type): those of guided matching and those of
  // the matching route.
  const double agreeing_px = 4e-3 * camera.width();
  std::vector<GuidedPair> guided_pairs;
  for (std::size_t i = 0; i < pairs.size(); ++i) guided_pairs.push_back({&evidence[i]->cloud, pairs[i].image});
  struct FinalEstimate {
    Eigen::Isometry3d start;  // where the refinement began: the verified pose, or guided matching's
    FactorSet points;
    std::optional<GuidedEvidence> guided;
    OptimisationResult refined;
  };
  // Guided matching can follow wrong matches away from a right pose (on a simulated local map, 10 matches took a
  // pose 0.25 deg off to 2.4 deg / 28 cm off, where the held-out edges aligned 0.39 times as well): its pose is
  // taken only where the edges do not flatly contradict it. Poses it brought nearer the truth aligned them 0.94-3
  // times as well as where it began on 13 local maps, but 0.65 times on a semi-structured dense scan, where the
  // pose it left (3.6 deg / 57 cm off) aligned better than the truth.
  // Matched narrower on sparser clouds, it must not lose the intensities' information either: on 19 simulated
  // 16-beam local maps, the one move that kept the edges (0.56 times) but went wrong (0.31 deg off to 2.9 deg /
  // 1 m) kept 0.83 of it; the right moves 0.98-1.25, among them one from 5.2 deg / 95 cm off to 0.13 deg (moves
  // within the bounds but away from the truth, 0.13 to 0.85 deg, kept 0.96-1.09).
  constexpr double kMinGuidedAlignment = 0.5, kMinGuidedInformation = 0.9;
  auto guidedFrom = [&](const Eigen::Isometry3d& start) -> std::optional<GuidedEvidence> {
    if (!options.guided_matching) return std::nullopt;
    auto guided = guidedEvidence(guided_pairs, camera, start);
    if (!guided) return guided;
    const double alignment = combinedScore(held_out_fine, guided->T_camera_lidar);
    if (alignment < kMinGuidedAlignment * combinedScore(held_out_fine, start)) return std::nullopt;
    if (guided->narrowed && informed &&
        informationBits(guided->T_camera_lidar) < kMinGuidedInformation * informationBits(start))
      return std::nullopt;
    return guided;
  };
  auto finalEstimate = [&](const Eigen::Isometry3d& verified_pose, const EdgeRefinementOptions& how) {
    FinalEstimate estimate{verified_pose, {}, std::nullopt, {}};
    const EdgeRefinementOptions* refinement = &how;
    estimate.guided = guidedFrom(verified_pose);
    if (estimate.guided) {
      estimate.start = estimate.guided->T_camera_lidar;
      estimate.points = estimate.guided->points;
      refinement = &fine_only;
    }
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const FactorSet agreeing = agreeingPointFactors(matched[i].matches, camera, estimate.start, agreeing_px, int(i));
      estimate.points.points.insert(estimate.points.points.end(), agreeing.points.begin(), agreeing.points.end());
    }
    estimate.refined = refineWithEdges(all_edges, estimate.points, estimate.start, *refinement);
    return estimate;
  };
  progress("refine", 0.0);
  const Eigen::Isometry3d verified_pose = best.refined.T_camera_lidar;
  const FinalEstimate final_estimate = finalEstimate(verified_pose, *best.options);
  const FactorSet& points = final_estimate.points;
  best.refined = final_estimate.refined;
  if (final_estimate.guided) {
    result.feature_counts["guided_point_matches"] = int(final_estimate.guided->points.points.size());
    result.statistics["guided_matching_rounds"] = final_estimate.guided->rounds;
  }
  result.statistics["verified_fine_only"] = best.options == &fine_only;
  result.statistics["verified_from_centre_sweep"] = best.from_centre_sweep;
  // The same estimate from a start half a degree and 3 cm away must reach the same answer, or the alignment has
  // no single optimum to trust. Guided matching is repeated from there; without it (or when it confirms nothing
  // from there) the edges are refined coarse to fine, since at full resolution alone they would not walk that
  // far. (Refined coarse to fine from nudged guided poses instead, right answers on 5 of 30 dense simulated scenes
  // ended 3.4-6.8 cm or 0.4-1.3 deg away: the coarse levels' bias.)
  const Vector6d nudge = (Vector6d() << 0.005, -0.005, 0.005, 0.017, -0.017, 0.017).finished();  // 0.5 deg, 3 cm
  std::optional<FinalEstimate> repeated;
  if (final_estimate.guided) repeated = finalEstimate(perturbLeft(verified_pose, nudge), fine_only);
  const bool guided_repeated = repeated && repeated->guided;
  const OptimisationResult check =
      guided_repeated ? repeated->refined
                      : refineWithEdges(all_edges, points, perturbLeft(final_estimate.start, nudge), refine);
  const double disagreement_deg =
      rotationAngleDeg(check.T_camera_lidar.rotation() * best.refined.T_camera_lidar.rotation().transpose());
  const double disagreement_m = (check.T_camera_lidar.translation() - best.refined.T_camera_lidar.translation()).norm();
  clock.lap("refine");
  result.statistics["restart_disagreement_deg"] = disagreement_deg;
  result.statistics["restart_disagreement_m"] = disagreement_m;
  result.T_camera_lidar = best.refined.T_camera_lidar;
  result.statistics["alignment_score"] = best.score;
  result.statistics["alignment_per_visible_point"] = best.score_per_visible;
  std::vector<JudgedPose> others;
  for (std::size_t i = 1; i < verified.size(); ++i) others.push_back(judged(verified[i]));
  Distinctness distinctness = judgeDistinctness(judged(best), others, ranking);
  // Where guided matching confirmed the winner from both starts it judges the rivals too: a basin whose edges
  // keep the winner from standing apart is no rival when guided matching from it confirms no pose outside the
  // winner's basin (on 13 photo-like simulated local maps it confirmed none of 113 verified poses 5-180 deg off
  // the truth; from 17 within 5 deg it confirmed 11 within 0.3 deg / 6 cm of it, and one 2.4 deg off, which the
  // edges now reject). The best few rival basins are tried; any left untried keeps the winner from standing apart.
  constexpr std::size_t kMaxRivalsTried = 4;
  const std::vector<std::size_t> rivals = edgeRivals(judged(best), others, ranking);  // indices into `others`
  if (!distinctness.distinct && guided_repeated && rivals.size() <= kMaxRivalsTried) {
    const Eigen::Matrix3d R_best = best.refined.T_camera_lidar.rotation();
    int ruled_out = 0;
    for (const std::size_t i : rivals) {
      const Eigen::Isometry3d& rival = verified[i + 1].refined.T_camera_lidar;
      const auto guided = guidedFrom(rival);
      if (guided && rotationAngleDeg(guided->T_camera_lidar.rotation() * R_best.transpose()) > ranking.distinct_deg)
        continue;
      std::erase_if(others, [&](const JudgedPose& p) {
        return rotationAngleDeg(p.R_camera_lidar * rival.rotation().transpose()) <= ranking.distinct_deg;
      });
      ++ruled_out;
    }
    result.statistics["rival_basins_ruled_out_by_matches"] = ruled_out;
    distinctness = judgeDistinctness(judged(best), others, ranking);
  }
  result.statistics["runner_up_score"] = distinctness.runner_up_edge_score;
  if (distinctness.runner_up_edge_score > 0)
    result.statistics["runner_up_angle_deg"] = distinctness.runner_up_angle_deg;
  if (informed) {
    result.statistics["intensity_information_bits"] = best.information;
    result.statistics["runner_up_information_bits"] = distinctness.runner_up_information;
  }
  result.statistics["peak_contrast"] = combinedPeakContrast(held_out_fine, best.refined.T_camera_lidar);
  if (pairs.size() > 1)
    for (std::size_t i = 0; i < pairs.size(); ++i)
      result.statistics["alignment_score_pair" + std::to_string(i + 1)] =
          combinedScore({held_out_fine[i]}, best.refined.T_camera_lidar);
  result.statistics["residual_rms_px"] = best.refined.rms_px;
  result.statistics["iterations"] = best.refined.iterations;
  for (const FeatureKind kind : best.refined.kinds) ++result.feature_counts[featureKindName(kind)];

  // 5. Uncertainty and warnings.
  // The Hessian's deviations are widened to what the alignment itself can tell apart (translation) and to how
  // far the feature types disagree (both).
  Eigen::Vector3d slides = indistinguishableShifts(held_out_fine, best.refined.T_camera_lidar);
  // Point matches pin the centre too: it can move no farther than both kinds of evidence allow. Guided matches are
  // as precise as guided matching's inlier threshold (sub-pixel peaks: 0.67-1.12 px RMS on dense simulated scans).
  const double matched_px = final_estimate.guided ? final_estimate.guided->inlier_px : agreeing_px;
  if (!points.points.empty())
    slides = slides.cwiseMin(indistinguishableShifts(points, camera, best.refined.T_camera_lidar, matched_px));
  // Guided matches anchor the translation one edge type alone would leave to slide (on a dense simulated scene,
  // from a right answer 0.8 cm off the truth, one edge type refined alone moved the camera centre 22 cm).
  const std::optional<Vector6d> type_spread =
      featureTypeSpread(all_edges, best.refined.T_camera_lidar, refine, final_estimate.guided ? points : FactorSet{});
  const Vector6d spread = type_spread.value_or(Vector6d::Zero());
  Vector6d widen = Vector6d::Ones();
  for (int k = 0; k < 6; ++k) {
    const double sd = std::sqrt(std::max(best.refined.covariance(k, k), 1e-12));
    const double floor = k < 3 ? spread[k] : std::max(spread[k], slides[k - 3]);
    widen[k] = std::max(1.0, floor / sd);
  }
  for (int k = 0; k < 3; ++k) {
    result.statistics[std::string("translation_slide_") + "xyz"[k] + "_m"] = slides[k];
    result.statistics[std::string("feature_type_spread_r") + "xyz"[k] + "_deg"] = spread[k] * kRadToDeg;
    result.statistics[std::string("feature_type_spread_t") + "xyz"[k] + "_m"] = spread[3 + k];
  }
  result.covariance = widen.asDiagonal() * best.refined.covariance * widen.asDiagonal();
  result.warnings = weakDirectionWarnings(*result.covariance);
  // The guess is judged as the answer is: an answer aligning the held-out edges worse than the guess did is the
  // search's word against the user's, and the user should hear of it.
  if (options.initial) {
    const double guess_score = combinedScore(held_out_fine, *options.initial);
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

  // 6. Honesty: an alignment that is not clearly better than chance, or than another distinct pose, is a failure.
  // Over 26 simulated dense cases (seeds 6000-6005 with and without a guess, 7000-7017), right answers beat
  // the runner-up by 2.15-5.9 times (the ranking's edge margin is 2) and settled within 0.45 deg / 4 cm on
  // restart; wrong ones mostly scored within 2 times of a distinct pose or moved on restart. Alignment per visible
  // point was 0.044-0.12 for right answers; near misses (0.3-2 deg, 12-31 cm: a local optimum where rotation and
  // translation errors cancel) settled at 0.035-0.040 on seeds 7200-7211 and 7300-7305, one of them passing every
  // other check.
  constexpr double kMinScore = 0.042, kMaxRestartDeg = 0.5, kMaxRestartM = 0.03;
  // Where guided matching confirmed the pose again from the nudged start, its matches carry the evidence: the
  // edges need only not contradict them (right answers so confirmed aligned 0.038-0.16 per visible point on 30
  // dense simulated scenes), and the answer must repeat within half the success bound (those right answers
  // repeated within 0-5.1 cm; the one near miss, 16 cm off, 33 cm away).
  constexpr double kMinScoreGuided = 0.03, kMaxRestartGuidedM = 0.05;
  const double min_score = guided_repeated ? kMinScoreGuided : kMinScore;
  const double max_restart_m = guided_repeated ? kMaxRestartGuidedM : kMaxRestartM;
  constexpr double kMaxSlideM = 0.1;  // success means within 10 cm
  // Feature types refined alone from right answers on 18 simulated dense scenes ended within 0.33 deg of them;
  // on the real LCE-Calib sweeps, where the result was 1.3-2.7 deg off, 0.3-1.0 deg away.
  constexpr double kMaxSpreadDeg = 0.5, kMaxSpreadM = 0.1;
  if (!allowedByGuess(best.refined.T_camera_lidar, search))
    return failed(result, "the refinement ended farther from the initial guess than it is trusted");
  if (best.score_per_visible < min_score)
    return notFound("no candidate aligns the LiDAR edges with the image edges (best alignment " +
                              std::to_string(best.score_per_visible) + " per visible edge point)");
  if (disagreement_deg > kMaxRestartDeg || disagreement_m > max_restart_m)
    return failed(result, fmt::format("refinement does not settle: a restart 0.5 deg and 3 cm away ends {:.2f} deg "
                                      "and {:.1f} cm from it",
                                      disagreement_deg, 100 * disagreement_m));
  int loosest_axis = 0;
  if (slides.maxCoeff(&loosest_axis) > kMaxSlideM)
    return failed(result, fmt::format("the translation is not determined: the camera centre can move {:.0f} cm along "
                                      "its {} axis with about the same alignment; more scenes (--pair) or a local "
                                      "map (--local-map) would pin it",
                                      100 * slides[loosest_axis], "xyz"[loosest_axis]));
  // Of 35 answers accepted on 88 simulated dense scans, local maps and single sweeps, each had a second type to check
  // it but one: a 16-beam room map accepted 1.02 deg off (its restart had moved 0.32 deg, the right ones' 0-0.15).
  if (!type_spread)
    return failed(result, "no second feature type checks the pose: refined alone, only one type keeps enough of "
                          "its edges on image edges");
  const double spread_deg = spread.head<3>().norm() * kRadToDeg, spread_m = spread.tail<3>().norm();
  if (spread_deg > kMaxSpreadDeg || spread_m > kMaxSpreadM)
    return failed(result, fmt::format("the feature types disagree: refined on one type alone the pose moves {:.2f} "
                                      "deg and {:.1f} cm",
                                      spread_deg, 100 * spread_m));
  const std::string scores =
      informed ? fmt::format("edge scores {:.4f} and {:.4f}, information {:.3f} and {:.3f} bits", best.score,
                             distinctness.runner_up_edge_score, best.information, distinctness.runner_up_information)
               : fmt::format("scores {:.4f} and {:.4f}", best.score, distinctness.runner_up_edge_score);
  if (distinctness.contradicted)
    return notFound("the edges prefer a distinct pose to the intensities' (" + scores + "): the scene is ambiguous");
  if (!distinctness.distinct)
    return notFound("two distinct poses align about equally well (" + scores + "): the scene is ambiguous");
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
