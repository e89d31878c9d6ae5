#include "raves/calib/final_estimate.hpp"

namespace raves {

FinalEstimator::FinalEstimator(std::vector<GuidedPair> guided_pairs, const std::vector<MatchedEvidence>& matched,
                               const std::vector<PairEdges>& all_edges, const RigJudges& judges,
                               const CameraModel& camera, const VerificationRefinements& refinements,
                               bool guided_matching)
    : guided_pairs_(std::move(guided_pairs)),
      matched_(matched),
      all_edges_(all_edges),
      judges_(judges),
      camera_(camera),
      refinements_(refinements),
      guided_matching_(guided_matching) {}

std::optional<GuidedEvidence> FinalEstimator::guidedFrom(const Eigen::Isometry3d& start,
                                                        std::optional<Eigen::Isometry3d> reference) const {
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
  if (!guided_matching_) return std::nullopt;
  auto guided = guidedEvidence(guided_pairs_, camera_, start);
  if (!guided) return guided;
  const Eigen::Isometry3d& judged_against = reference ? *reference : start;
  const double alignment = combinedScore(judges_.held_out_fine, guided->T_camera_lidar);
  if (alignment < kMinGuidedAlignment * combinedScore(judges_.held_out_fine, judged_against)) return std::nullopt;
  if (guided->narrowed && judges_.informed &&
      judges_.informationBits(guided->T_camera_lidar) <
          kMinGuidedInformation * judges_.informationBits(judged_against))
    return std::nullopt;
  return guided;
}

FinalEstimate FinalEstimator::edgeEstimate(const Eigen::Isometry3d& verified_pose,
                                           const EdgeRefinementOptions& how) const {
  FinalEstimate estimate{verified_pose, {}, std::nullopt, {}};
  addAgreeingMatches(estimate);
  estimate.refined = refineWithEdges(all_edges_, estimate.points, estimate.start, how);
  return estimate;
}

std::optional<FinalEstimate> FinalEstimator::guidedEstimate(const Eigen::Isometry3d& start,
                                                            const Eigen::Isometry3d& verified_pose) const {
  std::optional<GuidedEvidence> guided = guidedFrom(start, verified_pose);
  if (!guided) return std::nullopt;
  FinalEstimate estimate;
  estimate.start = guided->T_camera_lidar;
  estimate.points = guided->points;
  estimate.guided = std::move(guided);
  addAgreeingMatches(estimate);
  estimate.refined = refineWithEdges(all_edges_, estimate.points, estimate.start, refinements_.fine_only);
  return estimate;
}

void FinalEstimator::addAgreeingMatches(FinalEstimate& estimate) const {
  for (std::size_t i = 0; i < matched_.size(); ++i) {
    const FactorSet agreeing = agreeingPointFactors(matched_[i].matches, camera_, estimate.start, agreeingPx(), int(i));
    estimate.points.points.insert(estimate.points.points.end(), agreeing.points.begin(), agreeing.points.end());
  }
}

}  // namespace raves
