#pragma once
// The final estimate: every edge refined from the verified pose, refined as that pose was. Where the clouds are
// dense enough (accumulations, local maps), guided matching first moves the pose and the refinement runs at full
// resolution only: the edges converge from within about 0.3 deg of the truth (measured on simulated dense
// scans), the PnP pose is there, and the coarse levels would only add their bias. The matches the pose agrees
// with join as intensity point factors (the paper's third feature type): those of guided matching and those of
// the matching route.
#include <optional>
#include <vector>

#include "raves/calib/matched_evidence.hpp"
#include "raves/calib/rig_judges.hpp"
#include "raves/calib/verification.hpp"

namespace raves {

struct FinalEstimate {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();  ///< where the refinement began: verified or guided
  FactorSet points;                                         ///< the point factors it fitted with the edges
  std::optional<GuidedEvidence> guided;                     ///< guided matching's, when it confirmed the pose
  OptimisationResult refined;
};

/// Holds references to everything it is given, which must outlive it.
class FinalEstimator {
 public:
  FinalEstimator(std::vector<GuidedPair> guided_pairs, const std::vector<MatchedEvidence>& matched,
                 const std::vector<PairEdges>& all_edges, const RigJudges& judges, const CameraModel& camera,
                 const VerificationRefinements& refinements, bool guided_matching);

  /// Guided matching from `start`, its pose kept only where the judges do not contradict it: its held-out edges and
  /// information are compared with those at `reference` (by default `start` itself).
  std::optional<GuidedEvidence> guidedFrom(const Eigen::Isometry3d& start,
                                           std::optional<Eigen::Isometry3d> reference = std::nullopt) const;
  /// The final estimate from where guided matching, begun at `start`, confirms a pose the judges find not much
  /// worse than `verified_pose`, refined at full resolution; nothing where it confirms none.
  std::optional<FinalEstimate> guidedEstimate(const Eigen::Isometry3d& start,
                                              const Eigen::Isometry3d& verified_pose) const;
  /// The final estimate without guided matching: the edges and the matching route's agreeing matches refined
  /// from the verified pose with `how`.
  FinalEstimate edgeEstimate(const Eigen::Isometry3d& verified_pose, const EdgeRefinementOptions& how) const;
  /// Matching-route matches within this many pixels of the pose agree with it.
  double agreeingPx() const { return 4e-3 * camera_.width(); }

 private:
  /// The matching route's matches that agree with the estimate's start join its point factors.
  void addAgreeingMatches(FinalEstimate& estimate) const;

  std::vector<GuidedPair> guided_pairs_;
  const std::vector<MatchedEvidence>& matched_;
  const std::vector<PairEdges>& all_edges_;
  const RigJudges& judges_;
  const CameraModel& camera_;
  const VerificationRefinements& refinements_;
  bool guided_matching_;
};

}  // namespace raves
