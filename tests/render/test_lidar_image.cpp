#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "raves/render/lidar_image.hpp"
#include "render_test_util.hpp"

using namespace raves;
using raves::test::addPointAtPixel;

namespace {

LidarImageOptions plainOptions() {
  LidarImageOptions options;
  options.normalisation = IntensityNormalisation::None;
  return options;
}

std::size_t pointsInMap(const LidarImage& image) { return image.point_indices.size(); }

}  // namespace

TEST(LidarImage, PlanePointsAtPixelCentresLandOnThatPixel) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x) addPointAtPixel(cloud, camera, T, x, y, 5.0 + 0.01 * x, 100.0f);
  const LidarImage image = renderLidarImage(cloud, camera, T, plainOptions());
  ASSERT_EQ(image.intensity.width, camera.width());
  ASSERT_EQ(image.offsets.size(), std::size_t(camera.width() * camera.height() + 1));
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x) {
      const auto points = image.pointsAt(x, y);
      ASSERT_EQ(points.size(), 1u) << x << "," << y;
      EXPECT_EQ(points[0], std::uint32_t(y * camera.width() + x));
      EXPECT_NEAR(image.depth.at(x, y), 5.0 + 0.01 * x, 1e-5);
      EXPECT_NEAR(image.intensity.at(x, y), 100.0f / 255.0f, 1e-6);  // 0..255 data brought to 0..1
    }
}

TEST(LidarImage, PointsOffTheImageOrOutOfRangeAreLeftOut) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  addPointAtPixel(cloud, camera, T, -0.6, 10, 5.0);   // rounds to column -1
  addPointAtPixel(cloud, camera, T, 63.4, 10, 5.0);   // rounds to the last column: kept
  addPointAtPixel(cloud, camera, T, 10, 47.6, 5.0);   // rounds to row 48
  addPointAtPixel(cloud, camera, T, 10, 10, 0.05);    // nearer than min_depth
  cloud.points.push_back((T.inverse() * Eigen::Vector3d(0, 0, -5)).cast<float>());  // behind the camera
  cloud.intensity.push_back(0);
  const LidarImage image = renderLidarImage(cloud, camera, T, plainOptions());
  ASSERT_EQ(pointsInMap(image), 1u);
  EXPECT_EQ(image.pointsAt(63, 10)[0], 1u);
}

TEST(LidarImage, NearSurfaceHidesFarOne) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x) addPointAtPixel(cloud, camera, T, x, y, 10.0, 10.0f);
  const std::size_t far_count = cloud.size();
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width() / 2; ++x) addPointAtPixel(cloud, camera, T, x, y, 5.0, 200.0f);
  const LidarImage image = renderLidarImage(cloud, camera, T, plainOptions());
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x) {
      const auto points = image.pointsAt(x, y);
      ASSERT_EQ(points.size(), 1u);
      const bool near_half = x < camera.width() / 2;
      EXPECT_EQ(points[0] >= far_count, near_half) << x << "," << y;
      EXPECT_NEAR(image.depth.at(x, y), near_half ? 5.0 : 10.0, 1e-5);
      EXPECT_NEAR(image.intensity.at(x, y), near_half ? 200.0f / 255 : 10.0f / 255, 1e-6);
    }
  EXPECT_EQ(pointsInMap(image), far_count);
}

TEST(LidarImage, PointsOfOnePixelAreNearestFirstAndOccludedOnesDropped) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  // Within a 5 % margin of 10 m: 10.0, 10.4, 10.2 stay; 11 m is occluded.
  addPointAtPixel(cloud, camera, T, 20.2, 30.1, 10.4, 30.0f);
  addPointAtPixel(cloud, camera, T, 20.0, 30.0, 11.0, 255.0f);
  addPointAtPixel(cloud, camera, T, 19.8, 29.7, 10.0, 10.0f);
  addPointAtPixel(cloud, camera, T, 20.3, 30.4, 10.2, 20.0f);
  const LidarImage image = renderLidarImage(cloud, camera, T, plainOptions());
  const auto points = image.pointsAt(20, 30);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0], 2u);
  EXPECT_EQ(points[1], 3u);
  EXPECT_EQ(points[2], 0u);
  EXPECT_NEAR(image.depth.at(20, 30), 10.0, 1e-5);
  EXPECT_NEAR(image.intensity.at(20, 30), 20.0 / 255, 1e-6);  // the mean of the unoccluded three
  EXPECT_EQ(pointsInMap(image), 3u);
}

TEST(LidarImage, SplatCoversADiscAndKeepsTheNearerSurface) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  addPointAtPixel(cloud, camera, T, 20, 20, 8.0, 50.0f);
  addPointAtPixel(cloud, camera, T, 22, 20, 4.0, 50.0f);  // nearer, two pixels to the right
  LidarImageOptions options = plainOptions();
  options.splat_radius = 2;
  const LidarImage image = renderLidarImage(cloud, camera, T, options);
  int covered = 0;
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x) {
      const bool in_far = (x - 20) * (x - 20) + (y - 20) * (y - 20) <= 4;
      const bool in_near = (x - 22) * (x - 22) + (y - 20) * (y - 20) <= 4;
      const auto points = image.pointsAt(x, y);
      covered += !points.empty();
      if (in_near) {
        ASSERT_EQ(points.size(), 1u) << x << "," << y;  // the far point is occluded where the discs overlap
        EXPECT_EQ(points[0], 1u);
        EXPECT_NEAR(image.depth.at(x, y), 4.0, 1e-5);
      } else if (in_far) {
        ASSERT_EQ(points.size(), 1u);
        EXPECT_EQ(points[0], 0u);
      } else {
        EXPECT_TRUE(points.empty());
        EXPECT_EQ(image.depth.at(x, y), 0.0f);
      }
    }
  EXPECT_EQ(covered, 13 + 13 - 5);  // two 13-pixel discs two pixels apart share 5 pixels
}

TEST(LidarImage, NormalisationRanges) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  std::mt19937 rng(3);
  std::exponential_distribution<float> skewed(0.05f);  // mostly dark, a few bright: like real reflectivity
  PointCloud cloud;
  for (int y = 0; y < camera.height(); y += 2)
    for (int x = 0; x < camera.width(); ++x) addPointAtPixel(cloud, camera, T, x, y, 7.0, std::min(255.0f, skewed(rng)));
  const auto [lo_raw, hi_raw] = std::minmax_element(cloud.intensity.begin(), cloud.intensity.end());

  auto render = [&](IntensityNormalisation mode) {
    LidarImageOptions options;
    options.normalisation = mode;
    return renderLidarImage(cloud, camera, T, options);
  };
  auto stats = [&](const LidarImage& image) {
    std::vector<float> values;
    for (int y = 0; y < camera.height(); ++y)
      for (int x = 0; x < camera.width(); ++x) {
        if (y % 2) {
          EXPECT_EQ(image.intensity.at(x, y), 0.0f);  // empty rows stay 0
        } else {
          values.push_back(image.intensity.at(x, y));
        }
      }
    return values;
  };
  const auto none = stats(render(IntensityNormalisation::None));
  EXPECT_NEAR(*std::max_element(none.begin(), none.end()), *hi_raw / 255.0f, 1e-6);
  EXPECT_NEAR(*std::min_element(none.begin(), none.end()), *lo_raw / 255.0f, 1e-6);

  const auto minmax = stats(render(IntensityNormalisation::MinMax));
  EXPECT_FLOAT_EQ(*std::min_element(minmax.begin(), minmax.end()), 0.0f);
  EXPECT_FLOAT_EQ(*std::max_element(minmax.begin(), minmax.end()), 1.0f);

  const auto equalised = stats(render(IntensityNormalisation::HistogramEqualisation));
  EXPECT_GT(*std::min_element(equalised.begin(), equalised.end()), 0.0f);
  EXPECT_FLOAT_EQ(*std::max_element(equalised.begin(), equalised.end()), 1.0f);
  double mean = 0;
  for (float v : equalised) mean += v / equalised.size();
  EXPECT_NEAR(mean, 0.5, 0.05);  // equalised values spread evenly, unlike the skewed input
  for (std::size_t i = 1; i < none.size(); ++i) {  // and keep the order of the raw values
    if (none[i] > none[i - 1] + 1e-3f) {
      EXPECT_GE(equalised[i], equalised[i - 1]);
    }
  }
}

TEST(LidarImage, UnitIntensityIsKeptAndMissingIntensityShadesByDepth) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  addPointAtPixel(cloud, camera, T, 5, 5, 4.0, 0.25f);
  addPointAtPixel(cloud, camera, T, 6, 5, 8.0, 0.75f);
  const LidarImage with = renderLidarImage(cloud, camera, T, plainOptions());
  EXPECT_NEAR(with.intensity.at(5, 5), 0.25f, 1e-6);  // already 0..1: not rescaled
  EXPECT_NEAR(with.intensity.at(6, 5), 0.75f, 1e-6);

  cloud.intensity.clear();
  const LidarImage without = renderLidarImage(cloud, camera, T, plainOptions());
  EXPECT_GT(without.intensity.at(5, 5), without.intensity.at(6, 5));  // nearer is brighter
  EXPECT_GT(without.intensity.at(6, 5), 0.0f);
  EXPECT_LE(without.intensity.at(5, 5), 1.0f);
}

TEST(LidarImage, HoleFillingFillsGapsButMapsNoPoints) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  for (int y = 0; y < camera.height(); y += 2)  // every other row, like a sparse scan
    for (int x = 0; x < camera.width(); ++x) addPointAtPixel(cloud, camera, T, x, y, 6.0, 128.0f);
  LidarImageOptions options = plainOptions();
  options.fill_holes_radius = 1;
  const LidarImage image = renderLidarImage(cloud, camera, T, options);
  for (int y = 1; y < camera.height() - 1; y += 2)
    for (int x = 0; x < camera.width(); ++x) {
      EXPECT_NEAR(image.depth.at(x, y), 6.0, 1e-4);
      EXPECT_NEAR(image.intensity.at(x, y), 128.0 / 255, 1e-5);
      EXPECT_TRUE(image.pointsAt(x, y).empty());
    }
  EXPECT_EQ(pointsInMap(image), cloud.size());
}

TEST(LidarImage, EquirectangularSeesAllAround) {
  const EquirectangularCamera camera(360, 180);
  PointCloud cloud;
  for (int x = 0; x < 360; x += 10) addPointAtPixel(cloud, camera, Eigen::Isometry3d::Identity(), x, 90, 12.0, 1.0f);
  const LidarImage image = renderLidarImage(cloud, camera, Eigen::Isometry3d::Identity(), plainOptions());
  for (int x = 0, i = 0; x < 360; x += 10, ++i) {
    ASSERT_EQ(image.pointsAt(x, 90).size(), 1u) << x;
    EXPECT_EQ(image.pointsAt(x, 90)[0], std::uint32_t(i));
  }
}

TEST(LidarImage, OutputDoesNotDependOnThreadTiming) {
  const PinholeCamera camera(320, 240, 200, 200, 159.5, 119.5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1), range(2, 6), intensity(0, 255);
  PointCloud cloud;
  for (int i = 0; i < 200000; ++i) {  // many points per pixel, many ties in pixel, several threads
    cloud.points.emplace_back(u(rng) * 3, u(rng) * 3, std::round(range(rng) * 4) / 4);
    cloud.intensity.push_back(intensity(rng));
  }
  LidarImageOptions options;
  options.splat_radius = 1;
  const LidarImage a = renderLidarImage(cloud, camera, Eigen::Isometry3d::Identity(), options);
  const LidarImage b = renderLidarImage(cloud, camera, Eigen::Isometry3d::Identity(), options);
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.point_indices, b.point_indices);
  EXPECT_EQ(a.intensity.data, b.intensity.data);
  EXPECT_EQ(a.depth.data, b.depth.data);
}
