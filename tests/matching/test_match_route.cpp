#include <gtest/gtest.h>

#include <atomic>

#include "raves/core/transform.hpp"
#include "raves/matching/feature_matcher.hpp"
#include "raves/matching/match_route.hpp"
#include "raves/sim/simulation.hpp"

using namespace raves;

namespace {

double rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return rotationAngleDeg(a.linear().transpose() * b.linear());
}

PointCloud wall() {
  PointCloud cloud;
  for (float y = -5; y < 5; y += 0.05f)
    for (float z = -3; z < 3; z += 0.05f) cloud.points.emplace_back(8.0f, y, z);
  cloud.intensity.assign(cloud.size(), 0.4f);
  return cloud;
}

/// The default matcher behind a seam that does not allow overlapping calls, noting whether two ever overlapped.
class OneAtATime final : public Matcher {
 public:
  std::string name() const override { return "one-at-a-time"; }
  std::vector<ImageMatch> match(const ImageU8& lidar, const ImageU8& camera) const override {
    if (++running_ > 1) overlapped_ = true;
    auto matches = inner_.match(lidar, camera);
    --running_;
    return matches;
  }
  bool overlapped() const { return overlapped_; }

 private:
  FeatureMatcher inner_;
  mutable std::atomic<int> running_{0};
  mutable std::atomic<bool> overlapped_{false};
};

}  // namespace

TEST(MatchRoute, ViewsMatchedSideBySideGiveWhatTheyGiveOneAtATime) {
  sim::SimulationOptions o;
  o.scene = sim::SceneKind::Outdoor;
  o.lidar = sim::LidarKind::Os1_128;  // all around: the route renders several views
  o.seed = 502;
  o.image_width = 640;
  const sim::SimulatedCase c = sim::simulate(o);
  const FeatureMatcher side_by_side;
  const OneAtATime one_at_a_time;
  ASSERT_TRUE(side_by_side.concurrent());
  ASSERT_FALSE(one_at_a_time.concurrent());
  const MatchRouteResult a = runMatchRoute(c.clouds[c.image_frame], c.image, *c.camera, side_by_side);
  const MatchRouteResult b = runMatchRoute(c.clouds[c.image_frame], c.image, *c.camera, one_at_a_time);
  EXPECT_FALSE(one_at_a_time.overlapped());
  ASSERT_GT(a.matches_per_view.size(), 1u);
  EXPECT_EQ(a.matches_per_view, b.matches_per_view);
  ASSERT_FALSE(a.matches.empty());
  ASSERT_EQ(a.matches.size(), b.matches.size());
  for (std::size_t i = 0; i < a.matches.size(); ++i) {
    EXPECT_EQ(a.matches[i].point_index, b.matches[i].point_index);
    EXPECT_EQ(a.matches[i].view, b.matches[i].view);
    EXPECT_EQ(a.matches[i].q_image, b.matches[i].q_image);
  }
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  for (std::size_t i = 0; i < a.candidates.size(); ++i)
    EXPECT_TRUE(a.candidates[i].T_camera_lidar.isApprox(b.candidates[i].T_camera_lidar, 0.0));
}

TEST(MatchRoute, EmptyInputsGiveNoCandidates) {
  const PinholeCamera camera(320, 240, 250, 250, 160, 120);
  const FeatureMatcher matcher;
  EXPECT_TRUE(matchCandidates(PointCloud(), ImageU8(320, 240, 3, 100), camera, matcher).empty());
  EXPECT_TRUE(matchCandidates(wall(), ImageU8(), camera, matcher).empty());
}

TEST(MatchRoute, AFeaturelessSceneGivesNoCandidatesAndNoMatches) {
  const PinholeCamera camera(320, 240, 250, 250, 160, 120);
  const MatchRouteResult r = runMatchRoute(wall(), ImageU8(320, 240, 3, 100), camera, FeatureMatcher());
  EXPECT_TRUE(r.matches.empty());
  EXPECT_TRUE(r.candidates.empty());
  ASSERT_EQ(r.matches_per_view.size(), 1u);  // a wall in front: one narrow view
}

TEST(MatchRoute, AnImageOfAnotherSizeIsRejected) {
  const PinholeCamera camera(320, 240, 250, 250, 160, 120);
  EXPECT_THROW(runMatchRoute(wall(), ImageU8(100, 100, 3), camera, FeatureMatcher()), std::invalid_argument);
}

TEST(MatchRoute, RecoversTheRotationOfARandomMountingFromADenseScan) {
  sim::SimulationOptions o;
  o.scene = sim::SceneKind::Outdoor;
  o.lidar = sim::LidarKind::LivoxAvia;
  o.integration_s = 2.0;
  o.random_extrinsic = true;
  o.seed = 501;  // cross-modal matches are rare: here a quarter are right, enough for RANSAC
  o.image_width = 640;  // half size keeps the test short
  const sim::SimulatedCase c = sim::simulate(o);
  const MatchRouteResult r = runMatchRoute(c.clouds[c.image_frame], c.image, *c.camera, FeatureMatcher());
  ASSERT_FALSE(r.candidates.empty());
  const MatchedCandidate& best = r.candidates.front();
  EXPECT_LT(rotationErrorDeg(best.T_camera_lidar, c.T_camera_lidar), 2.0);
  // Its inliers are real correspondences: they reproject near their pixels under the ground truth.
  int close = 0;
  for (const auto& m : best.inliers) {
    const auto q = c.camera->project(c.T_camera_lidar * m.p_lidar);
    close += q && (*q - m.q_image).norm() < 8.0;
  }
  EXPECT_GE(close, int(0.7 * best.inliers.size()));
}
