#include "raves/calib/verification.hpp"

#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <limits>
#include <mutex>

#include "raves/calib/centre_sweep.hpp"
#include "raves/calib/closer_look.hpp"
#include "raves/core/transform.hpp"

namespace raves {

VerificationRefinements verificationRefinements(bool distribution_weights) {
  VerificationRefinements r;
  r.coarse_to_fine.optimiser.distribution_weights = distribution_weights;
  r.fine_only = r.coarse_to_fine;
  r.fine_only.start_level = 0;
  return r;
}

VerifiedPose verifyPose(const std::vector<PairEdges>& fit_edges, const RigJudges& judges,
                        const Eigen::Isometry3d& start, const VerificationRefinements& refinements, bool fine_only) {
  OptimisationResult r = refineWithEdges(fit_edges, {}, start, refinements.of(fine_only));
  // Ranked by alignment over all held-out points, so that a pose showing a few lucky points does not win; judged
  // per visible point, which is comparable across scenes and mountings. Ranked on the finest maps: the middle
  // maps' blur cannot tell decimetres of translation apart (measured: from the exact truth, a candidate 12 cm away
  // won on them).
  const double s = combinedScore(judges.held_out_fine, r.T_camera_lidar);
  const double visible = combinedVisibleFraction(judges.held_out_middle, r.T_camera_lidar);
  const double bits = judges.informed ? judges.informationBits(r.T_camera_lidar) : 0.0;
  return VerifiedPose{std::move(r), fine_only, s, visible > 0.02 ? s / visible : 0.0, bits};
}

JudgedPose judged(const VerifiedPose& v) {
  return JudgedPose{v.refined.T_camera_lidar.rotation(), v.score, v.information};
}

void rankVerified(std::vector<VerifiedPose>& list, const RankingOptions& ranking) {
  std::vector<JudgedPose> poses;
  for (const VerifiedPose& v : list) poses.push_back(judged(v));
  std::vector<VerifiedPose> ordered;
  for (const std::size_t i : rankJudgedPoses(poses, ranking)) ordered.push_back(std::move(list[i]));
  list = std::move(ordered);
}

void keepBasinUnlessEdgesPrefer(std::vector<VerifiedPose>& ranked, const Eigen::Matrix3d& R_before,
                                double distinct_deg) {
  auto inBasinBefore = [&](const VerifiedPose& v) {
    return rotationAngleDeg(v.refined.T_camera_lidar.rotation() * R_before.transpose()) <= distinct_deg;
  };
  if (inBasinBefore(ranked.front())) return;
  double best_before = -std::numeric_limits<double>::infinity();  // stays so when no pose of that basin is left
  for (const VerifiedPose& v : ranked)
    if (inBasinBefore(v)) best_before = std::max(best_before, v.score);
  if (ranked.front().score > best_before) return;
  std::stable_partition(ranked.begin(), ranked.end(), inBasinBefore);
  std::stable_sort(ranked.begin(), std::partition_point(ranked.begin(), ranked.end(), inBasinBefore),
                   [](const auto& a, const auto& b) { return a.score > b.score; });
}

std::vector<RotationCandidate> candidatesToVerify(const std::vector<RotationCandidate>& search_candidates,
                                                  const std::vector<RotationCandidate>& matched_candidates,
                                                  std::size_t pair_count, std::size_t searches_per_pair,
                                                  const RigJudges& judges) {
  // Each verified on all pairs together: the route finds rotations the search ranks low.
  const std::size_t search_count = std::min<std::size_t>(
      search_candidates.size(), std::max<std::size_t>(6, 2 * pair_count) * searches_per_pair);
  std::vector<RotationCandidate> to_verify(search_candidates.begin(), search_candidates.begin() + search_count);
  to_verify.insert(to_verify.end(), matched_candidates.begin(),
                   matched_candidates.begin() + std::min(matched_candidates.size(), 2 * pair_count));
  // The search's candidates the information agrees with best join those verified: on simulated local maps of
  // spinning LiDARs the edges ranked a candidate 1-9 deg from the truth 7th-60th, where its information ranked it
  // first to third. Three, not two: the OS1-128 room map 7505's candidate 5.1 deg off, the 13th by the edges and
  // third by the information, verified 0.81 deg / 8.1 cm off (20 maps: 16 right instead of 15, the rest the same).
  constexpr std::size_t kInformationProposals = 3;
  if (judges.informed && search_candidates.size() > search_count) {
    std::vector<std::pair<double, std::size_t>> by_information;
    for (std::size_t i = search_count; i < search_candidates.size(); ++i)
      by_information.push_back({judges.informationBits(search_candidates[i].T_camera_lidar), i});
    const std::size_t proposed = std::min(kInformationProposals, by_information.size());
    std::partial_sort(by_information.begin(), by_information.begin() + proposed, by_information.end(),
                      std::greater<>());
    for (std::size_t k = 0; k < proposed; ++k) to_verify.push_back(search_candidates[by_information[k].second]);
  }
  return to_verify;
}

namespace {

// The best pose of each of the `count` basins (rotations farther apart than `distinct_deg`) that follow the
// winner's, best first.
std::vector<Eigen::Isometry3d> runnerUpBasinLeaders(const std::vector<VerifiedPose>& ranked, double distinct_deg,
                                                    std::size_t count) {
  std::vector<Eigen::Isometry3d> leaders;
  for (const VerifiedPose& v : ranked) {
    if (leaders.size() > count) break;
    const Eigen::Isometry3d& T = v.refined.T_camera_lidar;
    const bool new_basin = std::none_of(leaders.begin(), leaders.end(), [&](const Eigen::Isometry3d& leader) {
      return rotationAngleDeg(T.rotation() * leader.rotation().transpose()) <= distinct_deg;
    });
    if (new_basin) leaders.push_back(T);
  }
  if (!leaders.empty()) leaders.erase(leaders.begin());
  return leaders;
}

}  // namespace

std::vector<VerifiedPose> verifyCandidates(const std::vector<RotationCandidate>& to_verify,
                                           const std::vector<PairEdges>& fit_edges, const RigJudges& judges,
                                           const VerificationRefinements& refinements, const RankingOptions& ranking,
                                           const FirstEstimateOptions& search,
                                           const std::function<void(double)>& progress) {
  // Refinement may carry a candidate the guess allowed out of its trust: such a pose contradicts the guess.
  auto dropBeyondGuess = [&](std::vector<VerifiedPose>& list) {
    std::erase_if(list, [&](const VerifiedPose& v) { return !allowedByGuess(v.refined.T_camera_lidar, search); });
  };
  // Candidates are verified side by side, each on its own: the same poses in the same order as one at a time.
  std::vector<std::array<VerifiedPose, 2>> per_candidate(to_verify.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  tbb::parallel_for(std::size_t(0), to_verify.size(), [&](std::size_t i) {
    // Two more starts than the candidate itself (measured on 18 dense cases: 9 right instead of 7).
    const RotationCandidate located = searchCentreAndRotation(
        judges.search_coarse, {judges.search_middle, judges.search_fine, judges.search_fine}, to_verify[i], 0.5, 0.25,
        2);
    // Refined coarse to fine and at full resolution only, both verified: the coarse levels give the basin but
    // also their own bias (from the exact truth of simulated scenes they walked 0.9-4.4 deg away on 3 of 8);
    // with both, 10 of 18 dense cases were right instead of 9, and 8 of 21 real pairs from a guess instead of 5.
    for (const bool fine_only : {false, true}) {
      VerifiedPose& v = per_candidate[i][fine_only];
      v = verifyPose(fit_edges, judges, located.T_camera_lidar, refinements, fine_only);
      spdlog::debug("candidate {}{}: search score {:.4f}, held-out score {:.4f}, {:.3f} bits, {} features", i,
                    fine_only ? " (fine only)" : "", to_verify[i].score, v.score, v.information, v.refined.active);
    }
    const std::lock_guard lock(progress_mutex);
    progress(double(++done) / double(to_verify.size()));
  });
  std::vector<VerifiedPose> verified;
  for (auto& both : per_candidate)
    for (VerifiedPose& v : both) verified.push_back(std::move(v));
  // The guess also refined where it stands: located like a search candidate, the exact ground truth of a KITTI
  // sweep was walked 6 deg off (the real pairs from their exact ground truth: 14 / 21 within the bounds with it, 11
  // without; from a guess 10 deg off, the same answers).
  if (search.initial) verified.push_back(verifyPose(fit_edges, judges, *search.initial, refinements, true));
  dropBeyondGuess(verified);
  if (verified.empty()) return verified;
  rankVerified(verified, ranking);
  // A closer look around the leaders of the two basins behind the winner's, each peak refined at full
  // resolution: the right basin need not lead (on a simulated room the truth's basin came third, behind two
  // half-turns, its pose 8.5 deg off; looked at closer, 1.0 deg off, then refined to 0.06 deg / 0.5 cm). The
  // winner's own basin is left to the centre sweep: looked at closer, a pose whose rotation and centre errors
  // cancel (3.2 deg / 48 cm off) led it on a simulated room, and the sweep around it missed the right centre.
  constexpr std::size_t kBasinsLookedAt = 2;
  const Eigen::Matrix3d R_leader_before = verified.front().refined.T_camera_lidar.rotation();
  std::vector<RotationCandidate> closer;
  for (const Eigen::Isometry3d& leader : runnerUpBasinLeaders(verified, ranking.distinct_deg, kBasinsLookedAt)) {
    const std::vector<RotationCandidate> peaks = lookCloser(judges.search_middle, judges.search_fine, leader);
    closer.insert(closer.end(), peaks.begin(), peaks.end());
  }
  std::vector<VerifiedPose> closer_verified(closer.size());
  tbb::parallel_for(std::size_t(0), closer.size(), [&](std::size_t i) {
    closer_verified[i] = verifyPose(fit_edges, judges, closer[i].T_camera_lidar, refinements, true);
  });
  std::move(closer_verified.begin(), closer_verified.end(), std::back_inserter(verified));
  dropBeyondGuess(verified);
  rankVerified(verified, ranking);
  keepBasinUnlessEdgesPrefer(verified, R_leader_before, ranking.distinct_deg);
  // The winner's camera centre swept, the rotation re-fitted at each: the best few are verified alike (measured
  // on 18 dense cases: 11 right instead of 10, 9 accepted instead of 7; a room 2.6 deg / 31 cm off ended 0.03 deg
  // / 0.2 cm off).
  const std::vector<RotationCandidate> swept = sweepCentres(
      judges.search_coarse, judges.search_middle, judges.search_fine, verified.front().refined.T_camera_lidar);
  std::vector<VerifiedPose> swept_verified(swept.size());
  tbb::parallel_for(std::size_t(0), swept.size(), [&](std::size_t i) {
    swept_verified[i] = verifyPose(fit_edges, judges, swept[i].T_camera_lidar, refinements, true);
    swept_verified[i].from_centre_sweep = true;
  });
  std::move(swept_verified.begin(), swept_verified.end(), std::back_inserter(verified));
  dropBeyondGuess(verified);
  rankVerified(verified, ranking);
  keepBasinUnlessEdgesPrefer(verified, R_leader_before, ranking.distinct_deg);
  return verified;
}

}  // namespace raves
