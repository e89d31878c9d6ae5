#pragma once
// Verification of the first estimate's candidates: each is located (its camera centre searched, its rotation
// re-polished), refined in 6 DoF on one half of the edges, and ranked by how the other half aligns (and by the
// intensities' information). Refinement pulls any pose onto some edges; only a right pose also aligns edges it
// never saw. The basins behind the winner's are then looked at closer, the winner's camera centre swept, and
// what both propose verified alike.
#include <functional>
#include <vector>

#include "raves/calib/candidate_ranking.hpp"
#include "raves/calib/first_estimate.hpp"
#include "raves/calib/refine_edges.hpp"
#include "raves/calib/rig_judges.hpp"

namespace raves {

struct VerifiedPose {
  OptimisationResult refined;
  bool fine_only = false;  ///< refined at full resolution only (else coarse to fine)
  double score = 0.0;      ///< held-out edge alignment over all held-out points
  double score_per_visible = 0.0;
  double information = 0.0;  ///< bits; 0 where the clouds have no intensity
  bool from_centre_sweep = false;
};

/// The refinements a verification uses: coarse to fine, and at full resolution only.
struct VerificationRefinements {
  EdgeRefinementOptions coarse_to_fine, fine_only;
  const EdgeRefinementOptions& of(bool at_full_resolution_only) const {
    return at_full_resolution_only ? fine_only : coarse_to_fine;
  }
};
VerificationRefinements verificationRefinements(bool distribution_weights);

/// Refines `start` on the fit edges, coarse to fine or at full resolution only, and judges the result.
VerifiedPose verifyPose(const std::vector<PairEdges>& fit_edges, const RigJudges& judges,
                        const Eigen::Isometry3d& start, const VerificationRefinements& refinements, bool fine_only);

JudgedPose judged(const VerifiedPose& v);

/// Ranks `list` best first (candidate_ranking.hpp).
void rankVerified(std::vector<VerifiedPose>& list, const RankingOptions& ranking);

/// Puts the basin of `R_before` (rotations within `distinct_deg`) first again, its poses best aligned first, unless
/// the pose ranked first lies elsewhere and aligns the held-out edges better than every pose of that basin. The
/// closer look sharpens every basin it looks at, and the information, which half-turns fool, can then rank a
/// sharpened wrong basin first (a simulated semi-structured scan: a half-turn with 0.69 of the right pose's edge
/// score and 2.8 times its information): the winning basin changes only on the edges' word.
void keepBasinUnlessEdgesPrefer(std::vector<VerifiedPose>& ranked, const Eigen::Matrix3d& R_before,
                                double distinct_deg);

/// The candidates worth verifying: the searches' best six (at least two per pair) per search of a pair, the
/// matching route's best two per pair, and the three further search candidates the intensities' information
/// prefers. `search_candidates` interleaves `searches_per_pair * pair_count` searches.
std::vector<RotationCandidate> candidatesToVerify(const std::vector<RotationCandidate>& search_candidates,
                                                  const std::vector<RotationCandidate>& matched_candidates,
                                                  std::size_t pair_count, std::size_t searches_per_pair,
                                                  const RigJudges& judges);

/// Every candidate verified, then a closer look around the best poses of the two basins behind the winner's, then
/// the winner's centre sweep; poses the guess does not allow are dropped. Ranked best first; empty when the guess
/// allows none. `progress` gets the fraction done.
std::vector<VerifiedPose> verifyCandidates(const std::vector<RotationCandidate>& to_verify,
                                           const std::vector<PairEdges>& fit_edges, const RigJudges& judges,
                                           const VerificationRefinements& refinements, const RankingOptions& ranking,
                                           const FirstEstimateOptions& search,
                                           const std::function<void(double)>& progress);

}  // namespace raves
