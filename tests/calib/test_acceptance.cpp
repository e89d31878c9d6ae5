// When an answer may be reported as a result: hand-built evidence on either side of each check.
#include <gtest/gtest.h>

#include "raves/calib/acceptance.hpp"

namespace raves {
namespace {

// Evidence a right answer on a dense scan gives: well aligned, settled, pinned, checked by a second type, distinct.
AnswerEvidence sound() {
  AnswerEvidence a;
  a.score_per_visible = 0.06;
  a.restart_deg = 0.1;
  a.restart_m = 0.01;
  a.slides = Eigen::Vector3d(0.02, 0.03, 0.05);
  a.type_spread = (Vector6d() << 0.001, 0.001, 0.001, 0.01, 0.01, 0.01).finished();
  a.distinctness.distinct = true;
  return a;
}

TEST(Acceptance, SoundEvidenceIsAccepted) { EXPECT_FALSE(refusal(sound()).has_value()); }

TEST(Acceptance, AnAnswerOutsideTheGuessIsRefused) {
  AnswerEvidence a = sound();
  a.within_guess = false;
  const auto r = refusal(a);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->nothing_aligns);
  EXPECT_NE(r->reason.find("initial guess"), std::string::npos);
}

TEST(Acceptance, WeakAlignmentMeansNothingAligns) {
  AnswerEvidence a = sound();
  a.score_per_visible = 0.035;
  const auto r = refusal(a);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->nothing_aligns);
  // Confirmed by guided matching from both starts, the same alignment only has to not contradict the matches.
  a.guided_repeated = true;
  EXPECT_FALSE(refusal(a).has_value());
}

TEST(Acceptance, ARestartThatEndsElsewhereIsRefused) {
  AnswerEvidence a = sound();
  a.restart_deg = 0.6;
  ASSERT_TRUE(refusal(a));
  EXPECT_NE(refusal(a)->reason.find("does not settle"), std::string::npos);
  a = sound();
  a.restart_m = 0.04;  // beyond 3 cm for edges alone, within 5 cm when guided matching repeated the answer
  EXPECT_TRUE(refusal(a).has_value());
  a.guided_repeated = true;
  EXPECT_FALSE(refusal(a).has_value());
}

TEST(Acceptance, ASlidingTranslationNamesItsAxis) {
  AnswerEvidence a = sound();
  a.slides.z() = 0.3;
  const auto r = refusal(a);
  ASSERT_TRUE(r);
  EXPECT_NE(r->reason.find("30 cm along its z axis"), std::string::npos) << r->reason;
}

TEST(Acceptance, WithoutASecondFeatureTypeOrWithTypesApartItIsRefused) {
  AnswerEvidence a = sound();
  a.type_spread.reset();
  ASSERT_TRUE(refusal(a));
  EXPECT_NE(refusal(a)->reason.find("no second feature type"), std::string::npos);
  a = sound();
  (*a.type_spread)[0] = 0.6 * kDegToRad;
  ASSERT_TRUE(refusal(a));
  EXPECT_NE(refusal(a)->reason.find("feature types disagree"), std::string::npos);
}

TEST(Acceptance, AnAmbiguousSceneMeansNothingAligns) {
  AnswerEvidence a = sound();
  a.distinctness.distinct = false;
  a.scores = "scores 0.05 and 0.04";
  auto r = refusal(a);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->nothing_aligns);
  EXPECT_NE(r->reason.find("scores 0.05 and 0.04"), std::string::npos);
  a = sound();
  a.distinctness.contradicted = true;
  r = refusal(a);
  ASSERT_TRUE(r);
  EXPECT_NE(r->reason.find("edges prefer a distinct pose"), std::string::npos);
}

}  // namespace
}  // namespace raves
