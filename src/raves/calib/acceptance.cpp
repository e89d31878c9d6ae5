#include "raves/calib/acceptance.hpp"

#include <fmt/format.h>

#include "raves/core/transform.hpp"

namespace raves {

std::optional<Refusal> refusal(const AnswerEvidence& answer) {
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
  const double min_score = answer.guided_repeated ? kMinScoreGuided : kMinScore;
  const double max_restart_m = answer.guided_repeated ? kMaxRestartGuidedM : kMaxRestartM;
  constexpr double kMaxSlideM = 0.1;  // success means within 10 cm
  // Feature types refined alone from right answers on 18 simulated dense scenes ended within 0.33 deg of them;
  // on the real LCE-Calib sweeps, where the result was 1.3-2.7 deg off, 0.3-1.0 deg away.
  constexpr double kMaxSpreadDeg = 0.5, kMaxSpreadM = 0.1;
  if (!answer.within_guess) return Refusal{"the refinement ended farther from the initial guess than it is trusted"};
  if (answer.score_per_visible < min_score)
    return Refusal{"no candidate aligns the LiDAR edges with the image edges (best alignment " +
                       std::to_string(answer.score_per_visible) + " per visible edge point)",
                   true};
  if (answer.restart_deg > kMaxRestartDeg || answer.restart_m > max_restart_m)
    return Refusal{fmt::format("refinement does not settle: a restart 0.5 deg and 3 cm away ends {:.2f} deg and "
                               "{:.1f} cm from it",
                               answer.restart_deg, 100 * answer.restart_m)};
  int loosest_axis = 0;
  if (answer.slides.maxCoeff(&loosest_axis) > kMaxSlideM)
    return Refusal{fmt::format("the translation is not determined: the camera centre can move {:.0f} cm along its "
                               "{} axis with about the same alignment; more scenes (--pair) or a local map "
                               "(--local-map) would pin it",
                               100 * answer.slides[loosest_axis], "xyz"[loosest_axis])};
  // Of 35 answers accepted on 88 simulated dense scans, local maps and single sweeps, each had a second type to check
  // it but one: a 16-beam room map accepted 1.02 deg off (its restart had moved 0.32 deg, the right ones' 0-0.15).
  if (!answer.type_spread)
    return Refusal{"no second feature type checks the pose: refined alone, only one type keeps enough of its edges "
                   "on image edges"};
  const double spread_deg = answer.type_spread->head<3>().norm() * kRadToDeg;
  const double spread_m = answer.type_spread->tail<3>().norm();
  if (spread_deg > kMaxSpreadDeg || spread_m > kMaxSpreadM)
    return Refusal{fmt::format("the feature types disagree: refined on one type alone the pose moves {:.2f} deg and "
                               "{:.1f} cm",
                               spread_deg, 100 * spread_m)};
  if (answer.distinctness.contradicted)
    return Refusal{"the edges prefer a distinct pose to the intensities' (" + answer.scores + "): the scene is ambiguous",
                   true};
  if (!answer.distinctness.distinct)
    return Refusal{"two distinct poses align about equally well (" + answer.scores + "): the scene is ambiguous", true};
  return std::nullopt;
}

}  // namespace raves
