#pragma once
// Honesty: whether a calibration's answer may be reported as a result. An alignment that is not clearly better
// than chance or than another distinct pose, that a restart does not repeat, whose translation can slide, or
// that no second feature type checks, is a failure, with the reason.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "raves/calib/candidate_ranking.hpp"
#include "raves/core/transform.hpp"

namespace raves {

/// What the pipeline measured of its answer.
struct AnswerEvidence {
  bool within_guess = true;         ///< the answer lies where the initial guess (if any) trusts it
  double score_per_visible = 0.0;   ///< held-out edge alignment per visible edge point
  bool guided_repeated = false;     ///< guided matching confirmed the answer from the verified and the nudged start
  double restart_deg = 0.0, restart_m = 0.0;  ///< how far the restart from a nudged start ended from the answer
  Eigen::Vector3d slides = Eigen::Vector3d::Zero();  ///< how far the camera centre can slide per axis (m)
  std::optional<Vector6d> type_spread;  ///< how far the feature types, refined alone, move it; none: no second type
  Distinctness distinctness;
  std::string scores;  ///< the winner's and runner-up's scores, for the message
};

struct Refusal {
  std::string reason;
  bool nothing_aligns = false;  ///< no candidate was good enough (rather than the answer failing a check)
};

/// Why the answer must be reported as failed, or nothing when it may be accepted.
std::optional<Refusal> refusal(const AnswerEvidence& answer);

}  // namespace raves
