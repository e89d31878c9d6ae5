// The ranking of verified candidates by the edges and the intensities' information, and when its winner stands
// apart: hand-built poses with known scores.
#include <gtest/gtest.h>

#include "raves/calib/candidate_ranking.hpp"
#include "raves/core/transform.hpp"

namespace raves {
namespace {

// A pose turned `deg` about the camera's y axis.
JudgedPose pose(double deg, double edge_score, double information = 0.0) {
  return {expSO3(Eigen::Vector3d(0, deg * kDegToRad, 0)), edge_score, information};
}

RankingOptions informed() {
  RankingOptions options;
  options.informed = true;
  return options;
}

using Order = std::vector<std::size_t>;

TEST(CandidateRanking, WithoutInformationTheEdgesRank) {
  const std::vector<JudgedPose> poses = {pose(0, 0.02, 0.9), pose(90, 0.05, 0.1), pose(180, 0.03, 0.5)};
  EXPECT_EQ(rankJudgedPoses(poses, RankingOptions{}), (Order{1, 2, 0}));
}

TEST(CandidateRanking, MuchMoreInformationOutweighsSomewhatWeakerEdges) {
  // A local map's shape: the edges prefer a pose 180 deg off, the information a right pose by three times.
  const std::vector<JudgedPose> poses = {pose(180, 0.0071, 0.2), pose(0, 0.0047, 0.63)};
  EXPECT_EQ(rankJudgedPoses(poses, informed()), (Order{1, 0}));
}

TEST(CandidateRanking, InformationCountsOnlyWhereTheEdgesAreComparable) {
  // 0.37 of the best edge score: its information, however high, does not count.
  const std::vector<JudgedPose> poses = {pose(0, 0.0231, 0.44), pose(177, 0.0086, 2.0)};
  EXPECT_EQ(rankJudgedPoses(poses, informed()), (Order{0, 1}));
}

TEST(CandidateRanking, WithinTheWinnersBasinTheEdgesPick) {
  // Poses 1 deg apart are one basin: ranked first by its information, the basin's best edges go first.
  const std::vector<JudgedPose> poses = {pose(90, 0.5, 0.4), pose(0, 1.0, 0.5), pose(1, 0.95, 0.9)};
  EXPECT_EQ(rankJudgedPoses(poses, informed()), (Order{1, 2, 0}));
}

TEST(CandidateRanking, EitherJudgeSetsTheWinnerApart) {
  const RankingOptions options = informed();
  const JudgedPose winner = pose(0, 0.05, 0.6);
  // The edges by 2.5 times.
  EXPECT_TRUE(judgeDistinctness(winner, {pose(90, 0.02, 0.59)}, options).distinct);
  // The information by 1.6 times, the edges by 1.2.
  EXPECT_TRUE(judgeDistinctness(winner, {pose(90, 0.042, 0.375)}, options).distinct);
  // Neither.
  const Distinctness neither = judgeDistinctness(winner, {pose(90, 0.042, 0.5)}, options);
  EXPECT_FALSE(neither.distinct);
  EXPECT_DOUBLE_EQ(neither.runner_up_edge_score, 0.042);
  EXPECT_DOUBLE_EQ(neither.runner_up_information, 0.5);
  EXPECT_NEAR(neither.runner_up_angle_deg, 90.0, 1e-9);
  // Without information only the edges count.
  EXPECT_FALSE(judgeDistinctness(winner, {pose(90, 0.042, 0.375)}, RankingOptions{}).distinct);
}

TEST(CandidateRanking, TheEdgesVetoTheInformationNotTheOtherWay) {
  const RankingOptions options = informed();
  const Distinctness vetoed = judgeDistinctness(pose(0, 0.01, 0.9), {pose(120, 0.025, 0.3)}, options);
  EXPECT_TRUE(vetoed.contradicted);
  const Distinctness kept = judgeDistinctness(pose(0, 0.05, 0.3), {pose(120, 0.01, 0.9)}, options);
  EXPECT_FALSE(kept.contradicted);
  EXPECT_TRUE(kept.distinct);
}

TEST(CandidateRanking, PosesOfTheWinnersBasinAreNoRunnerUp) {
  const Distinctness d = judgeDistinctness(pose(0, 0.05, 0.6), {pose(2, 0.049, 0.6)}, informed());
  EXPECT_TRUE(d.distinct);
  EXPECT_DOUBLE_EQ(d.runner_up_edge_score, 0.0);
}

TEST(CandidateRanking, EdgeRivalsAreOnePerBasinBestFirst) {
  const JudgedPose winner = pose(0, 0.05);
  const std::vector<JudgedPose> others = {
      pose(2, 0.049),    // the winner's basin
      pose(90, 0.03),    // a rival basin ...
      pose(95, 0.04),    // ... whose best this is
      pose(180, 0.02),   // aligns less than half as well: no rival
      pose(150, 0.026),  // just more than half as well
  };
  EXPECT_EQ(edgeRivals(winner, others, RankingOptions{}), (Order{2, 4}));
  EXPECT_TRUE(edgeRivals(pose(0, 0.05), {pose(90, 0.02)}, RankingOptions{}).empty());
}

}  // namespace
}  // namespace raves
