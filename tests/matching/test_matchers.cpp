#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "raves/core/error.hpp"
#include "raves/matching/feature_matcher.hpp"
#include "raves/matching/xfeat_matcher.hpp"
#include "test_support.hpp"

using namespace raves;

namespace {

/// Overlapping rectangles of random grey: corners and edges every detector finds, with no value 0 (which would
/// mean "no return").
ImageU8 textureImage(int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(0, w - 1), y(0, h - 1), size(4, 40), grey(1, 255);
  ImageU8 image(w, h, 1, 128);
  for (int k = 0; k < 600; ++k) {
    const int x0 = x(rng), y0 = y(rng), x1 = std::min(w, x0 + size(rng)), y1 = std::min(h, y0 + size(rng));
    const auto value = std::uint8_t(grey(rng));
    for (int yy = y0; yy < y1; ++yy)
      for (int xx = x0; xx < x1; ++xx) image.at(xx, yy) = value;
  }
  return image;
}

ImageU8 shifted(const ImageU8& image, int dx, int dy) {
  ImageU8 out(image.width, image.height, 1, 128);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.contains(x - dx, y - dy)) out.at(x, y) = image.at(x - dx, y - dy);
  return out;
}

/// Of the matches, how many move by (dx, dy) within `tolerance` px.
int consistentWithShift(const std::vector<ImageMatch>& matches, float dx, float dy, float tolerance) {
  return int(std::count_if(matches.begin(), matches.end(), [&](const ImageMatch& m) {
    return (m.camera_pixel - m.lidar_pixel - Eigen::Vector2f(dx, dy)).norm() < tolerance;
  }));
}

std::vector<FeatureMatcherOptions> everyFeatureMatcher() {
  std::vector<FeatureMatcherOptions> all;
  for (auto detector : {FeatureDetector::Sift, FeatureDetector::Orb, FeatureDetector::Akaze})
    for (auto preprocess : {FeaturePreprocess::None, FeaturePreprocess::GradientMagnitude, FeaturePreprocess::LocalContrast}) {
      FeatureMatcherOptions o;
      o.detector = detector;
      o.preprocess = preprocess;
      all.push_back(o);
    }
  return all;
}

std::optional<std::filesystem::path> xfeatModel() {
  const auto data = test::sharedData();
  if (!data) return std::nullopt;
  const auto model = *data / ".." / "models" / "xfeat" / "xfeat.onnx";
  if (!std::filesystem::exists(model)) return std::nullopt;
  return model;
}

}  // namespace

TEST(FeatureMatcher, EveryVariantFindsAShiftedCopy) {
  const ImageU8 a = textureImage(320, 240, 4);
  const ImageU8 b = shifted(a, 17, -9);
  for (const auto& options : everyFeatureMatcher()) {
    const FeatureMatcher matcher(options);
    const auto matches = matcher.match(a, b);
    ASSERT_GE(matches.size(), 20u) << matcher.name();
    // Mutual, ratio-tested matches on an exact copy are mostly right (ORB positions are pyramid-level coarse).
    EXPECT_GE(consistentWithShift(matches, 17, -9, 2.0f), int(0.7 * matches.size())) << matcher.name();
  }
}

TEST(FeatureMatcher, EmptyAndFeaturelessImagesGiveNoMatches) {
  const ImageU8 texture = textureImage(200, 150, 2);
  const ImageU8 flat(200, 150, 1, 90);
  const ImageU8 no_returns(200, 150, 1, 0);
  for (const auto& options : everyFeatureMatcher()) {
    const FeatureMatcher matcher(options);
    EXPECT_TRUE(matcher.match(ImageU8(), texture).empty()) << matcher.name();
    EXPECT_TRUE(matcher.match(texture, ImageU8()).empty()) << matcher.name();
    EXPECT_TRUE(matcher.match(flat, flat).empty()) << matcher.name();
    EXPECT_TRUE(matcher.match(no_returns, texture).empty()) << matcher.name();  // 0 is "no return"
  }
}

TEST(FeatureMatcher, ColourImagesAreRejected) {
  EXPECT_THROW(FeatureMatcher().match(ImageU8(10, 10, 3), ImageU8(10, 10, 1)), std::invalid_argument);
}

TEST(FeatureMatcher, NamesSayDetectorAndPreprocessing) {
  FeatureMatcherOptions o;
  o.detector = FeatureDetector::Orb;
  o.preprocess = FeaturePreprocess::LocalContrast;
  EXPECT_EQ(FeatureMatcher(o).name(), "orb-contrast");
}

TEST(FeatureMatcher, APreparedCameraMatchesEachRenderingAsItsPairWould) {
  const ImageU8 camera = textureImage(320, 240, 8);
  const std::vector<Eigen::Vector2i> shifts{{-17, 9}, {11, 5}, {0, -13}};
  for (const FeatureDetector detector : {FeatureDetector::Akaze, FeatureDetector::Sift}) {
    FeatureMatcherOptions options;
    options.detector = detector;
    const FeatureMatcher matcher(options);
    const auto prepared = matcher.prepare(camera);
    for (const Eigen::Vector2i& shift : shifts) {
      const ImageU8 lidar = shifted(camera, shift.x(), shift.y());
      const auto once = prepared->match(lidar);
      const auto pair = matcher.match(lidar, camera);
      ASSERT_EQ(once.size(), pair.size()) << matcher.name();
      for (std::size_t i = 0; i < once.size(); ++i) {
        EXPECT_EQ(once[i].lidar_pixel, pair[i].lidar_pixel);
        EXPECT_EQ(once[i].camera_pixel, pair[i].camera_pixel);
      }
      // The camera features stay the camera's: each rendering's matches undo its own shift.
      ASSERT_GE(once.size(), 20u) << matcher.name();
      EXPECT_GE(consistentWithShift(once, -shift.x(), -shift.y(), 2.0f), int(0.7 * once.size())) << matcher.name();
    }
  }
}

TEST(Matcher, TheDefaultPreparationKeepsItsOwnCopyOfTheCamera) {
  // Reports the camera image it was given through the match's camera pixel.
  struct EchoMatcher final : Matcher {
    std::string name() const override { return "echo"; }
    std::vector<ImageMatch> match(const ImageU8& lidar, const ImageU8& camera) const override {
      return {{{float(lidar.width), 0.0f}, {float(camera.width), float(camera.at(0, 0))}, 1.0f}};
    }
  };
  const EchoMatcher matcher;
  std::unique_ptr<const PreparedCamera> prepared;
  {
    const ImageU8 camera(64, 32, 1, 77);
    prepared = matcher.prepare(camera);
  }
  const auto matches = prepared->match(ImageU8(16, 8, 1, 5));
  ASSERT_EQ(matches.size(), 1u);
  EXPECT_EQ(matches[0].lidar_pixel, Eigen::Vector2f(16, 0));
  EXPECT_EQ(matches[0].camera_pixel, Eigen::Vector2f(64, 77));
}

TEST(XFeatMatcher, AMissingModelIsAnInputError) {
  EXPECT_THROW(XFeatMatcher("/nonexistent/xfeat.onnx"), InputError);
}

TEST(XFeatMatcher, FindsAShiftedCopy) {
  const auto model = xfeatModel();
  if (!model) GTEST_SKIP() << "../shared/models/xfeat/xfeat.onnx is absent: skipped";
  const XFeatMatcher matcher(model->string());
  const ImageU8 a = textureImage(640, 480, 6);
  const auto matches = matcher.match(a, shifted(a, 24, 16));
  ASSERT_GE(matches.size(), 50u);
  // Keypoints are found on the network's 640 x 640 grid, so positions are good to about a pixel of the original.
  EXPECT_GE(consistentWithShift(matches, 24, 16, 2.0f), int(0.6 * matches.size()));
  EXPECT_TRUE(matcher.match(ImageU8(640, 480, 1, 0), a).empty());
  EXPECT_TRUE(matcher.match(a, ImageU8()).empty());
  // The camera's keypoints, found once, match each rendering as the pair would.
  const ImageU8 other = shifted(a, -12, 8);
  const auto prepared = matcher.prepare(a);
  for (const ImageU8* lidar : {&a, &other}) {
    const auto once = prepared->match(*lidar);
    const auto pair = matcher.match(*lidar, a);
    ASSERT_EQ(once.size(), pair.size());
    for (std::size_t i = 0; i < once.size(); ++i) EXPECT_EQ(once[i].camera_pixel, pair[i].camera_pixel);
  }
}
