// Which basin leads after the closer look: the one that led before, unless the edges prefer the new leader.
#include <gtest/gtest.h>

#include "raves/calib/verification.hpp"
#include "raves/core/transform.hpp"

namespace raves {
namespace {

VerifiedPose poseAt(const Eigen::Vector3d& rotation_vector_deg, double edge_score, double information) {
  VerifiedPose v;
  v.refined.T_camera_lidar.linear() = expSO3(rotation_vector_deg * kDegToRad);
  v.score = edge_score;
  v.information = information;
  return v;
}

const Eigen::Matrix3d kLedBefore = Eigen::Matrix3d::Identity();

TEST(KeepBasin, AHalfTurnTheInformationRanksFirstYieldsToTheBasinThatLedWhenTheEdgesPreferThatBasin) {
  std::vector<VerifiedPose> ranked{poseAt({0, 0, 177}, 0.0174, 0.38), poseAt({0, 0, -176}, 0.0149, 0.45),
                                   poseAt({3, 0, 0}, 0.0170, 0.32), poseAt({0, 2, 1}, 0.0252, 0.16)};
  keepBasinUnlessEdgesPrefer(ranked, kLedBefore, 12.0);
  ASSERT_EQ(ranked.size(), 4u);
  EXPECT_DOUBLE_EQ(ranked[0].score, 0.0252);  // the basin that led, best aligned first
  EXPECT_DOUBLE_EQ(ranked[1].score, 0.0170);
  EXPECT_DOUBLE_EQ(ranked[2].score, 0.0174);  // the rest in their order
  EXPECT_DOUBLE_EQ(ranked[3].score, 0.0149);
}

TEST(KeepBasin, ANewLeaderTheEdgesPreferStaysFirst) {
  std::vector<VerifiedPose> ranked{poseAt({0, 0, 179}, 0.0244, 0.55), poseAt({1, 0, 0}, 0.0194, 0.61),
                                   poseAt({0, 0, 172}, 0.0099, 0.76)};
  keepBasinUnlessEdgesPrefer(ranked, kLedBefore, 12.0);
  EXPECT_DOUBLE_EQ(ranked[0].score, 0.0244);
  EXPECT_DOUBLE_EQ(ranked[1].score, 0.0194);
  EXPECT_DOUBLE_EQ(ranked[2].score, 0.0099);
}

TEST(KeepBasin, TheOrderStandsWhenTheBasinThatLedStillLeadsOrHasNoPoseLeft) {
  std::vector<VerifiedPose> leading{poseAt({0, 5, 0}, 0.010, 0.5), poseAt({0, 0, 180}, 0.030, 0.2)};
  keepBasinUnlessEdgesPrefer(leading, kLedBefore, 12.0);
  EXPECT_DOUBLE_EQ(leading[0].score, 0.010);
  std::vector<VerifiedPose> gone{poseAt({0, 0, 90}, 0.010, 0.5), poseAt({0, 0, 180}, 0.030, 0.2)};
  keepBasinUnlessEdgesPrefer(gone, kLedBefore, 12.0);
  EXPECT_DOUBLE_EQ(gone[0].score, 0.010);
}

}  // namespace
}  // namespace raves
