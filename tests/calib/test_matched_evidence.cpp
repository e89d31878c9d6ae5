#include <gtest/gtest.h>

#include "raves/calib/matched_evidence.hpp"

using namespace raves;

namespace {

// `count` points in the 1 x 1 degree direction cell whose lower corner is (azimuth, elevation) degrees.
void addCell(PointCloud& cloud, double azimuth_deg, double elevation_deg, int count) {
  const double a = (azimuth_deg + 0.5) * M_PI / 180, e = (elevation_deg + 0.5) * M_PI / 180;
  for (int i = 0; i < count; ++i) {
    const float range = 2.0f + i;
    cloud.points.push_back(Eigen::Vector3f(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)) * range);
  }
}

/// Finds nothing, and notes the width of every camera image it was given.
class WidthRecorder final : public Matcher {
 public:
  std::string name() const override { return "width-recorder"; }
  std::vector<ImageMatch> match(const ImageU8&, const ImageU8& camera) const override {
    widths.push_back(camera.width);
    return {};
  }
  mutable std::vector<int> widths;
};

PointCloud photoLikeCloud() {
  PointCloud cloud;
  for (int azimuth = -10; azimuth < 10; ++azimuth)
    for (int elevation = -5; elevation < 5; ++elevation) addCell(cloud, azimuth, elevation, 2 * int(kPhotoLikeDensity));
  return cloud;
}

}  // namespace

TEST(MatchedEvidence, WhereTheFullWidthFindsNothingTheRouteRunsAgainAtHalfOfIt) {
  const PinholeCamera wide(1600, 900, 1200, 1200, 800, 450);
  const WidthRecorder matcher;
  const MatchedEvidence evidence = matchedEvidence(photoLikeCloud(), ImageU8(1600, 900), wide, matcher);
  EXPECT_TRUE(evidence.skipped_because.empty());
  EXPECT_TRUE(evidence.candidates.empty());
  const int full = MatchRouteOptions{}.max_image_width;
  EXPECT_EQ(matcher.widths, (std::vector<int>{full, full / 2}));
}

TEST(MatchedEvidence, ACameraNoWiderThanHalfTheWidthIsMatchedOnce) {
  const int half = MatchRouteOptions{}.max_image_width / 2;
  const PinholeCamera narrow(half, half * 3 / 4, half, half, half / 2.0, half * 3 / 8.0);
  const WidthRecorder matcher;
  matchedEvidence(photoLikeCloud(), ImageU8(narrow.width(), narrow.height()), narrow, matcher);
  EXPECT_EQ(matcher.widths, (std::vector<int>{half}));
}

TEST(MatchedEvidence, AngularDensityIsPointsPerOccupiedDegreeCell) {
  PointCloud cloud;
  addCell(cloud, 10, 0, 30);
  addCell(cloud, -120, 20, 10);
  addCell(cloud, 179, -5, 20);
  EXPECT_DOUBLE_EQ(angularDensity(cloud), 20.0);
  EXPECT_DOUBLE_EQ(angularDensity(PointCloud()), 0.0);
}

TEST(MatchedEvidence, SparseCloudsSkipTheRoute) {
  PointCloud cloud;
  addCell(cloud, 0, 0, 5);
  const PinholeCamera camera(320, 240, 300, 300, 160, 120);
  const MatchedEvidence evidence = matchedEvidence(cloud, ImageU8(320, 240), camera, *makeDefaultMatcher());
  EXPECT_TRUE(evidence.candidates.empty());
  EXPECT_NE(evidence.skipped_because.find("5 points per square degree"), std::string::npos);
}

TEST(MatchedEvidence, OnlyMatchesThePoseAgreesWithBecomePointFactors) {
  const PinholeCamera camera(640, 480, 500, 500, 320, 240);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.1, 0, 0);
  std::vector<LiftedMatch> matches(3);
  matches[0].p_lidar = {0, 0, 5};      // projects to (330, 240)
  matches[0].q_image = {331, 240};     // 1 px away: kept
  matches[1].p_lidar = {1, 0, 5};      // projects to (430, 240)
  matches[1].q_image = {430, 250};     // 10 px away: dropped
  matches[2].p_lidar = {0, 0, -5};     // behind the camera: dropped
  matches[2].q_image = {330, 240};
  const FactorSet factors = agreeingPointFactors(matches, camera, T, 3.0);
  ASSERT_EQ(factors.points.size(), 1u);
  EXPECT_TRUE(factors.lines.empty());
  EXPECT_EQ(factors.points[0].p_lidar, matches[0].p_lidar);
  EXPECT_EQ(factors.points[0].q_image, matches[0].q_image);
  EXPECT_EQ(factors.points[0].kind, FeatureKind::IntensityPoint);
}

TEST(MatchedEvidence, GuidedMatchingNarrowsInProportionBelowPhotoLikeDensity) {
  const int photo_like_width = GuidedMatchingOptions{}.max_image_width;
  EXPECT_EQ(guidedMatchingFor(2 * kPhotoLikeDensity).max_image_width, photo_like_width);
  EXPECT_EQ(guidedMatchingFor(kPhotoLikeDensity).max_image_width, photo_like_width);
  EXPECT_EQ(guidedMatchingFor(kPhotoLikeDensity / 2).max_image_width, photo_like_width / 2);
  // Matched at half the width, its inlier threshold is twice as many pixels of a photo-like-width image.
  const PinholeCamera camera(photo_like_width, 720, 900, 900, photo_like_width / 2.0, 360);
  EXPECT_DOUBLE_EQ(guidedInlierPx(camera, guidedMatchingFor(kPhotoLikeDensity / 2)),
                   2 * guidedInlierPx(camera, guidedMatchingFor(kPhotoLikeDensity)));
}
