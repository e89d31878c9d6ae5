#include <gtest/gtest.h>

#include "raves/render/colourise.hpp"
#include "render_test_util.hpp"

using namespace raves;
using raves::test::addPointAtPixel;

namespace {

// Left half red, right half blue (BGR storage).
ImageU8 twoColourImage(const CameraModel& camera) {
  ImageU8 image(camera.width(), camera.height(), 3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      image.at(x, y, x < image.width / 2 ? 2 : 0) = 200;
      image.at(x, y, 1) = 10;
    }
  return image;
}

}  // namespace

TEST(Colourise, VisiblePointsTakeTheImageColourAndOccludedOnesStayGrey) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  addPointAtPixel(cloud, camera, T, 10, 20, 5.0);   // 0: left, in front
  addPointAtPixel(cloud, camera, T, 50, 20, 5.0);   // 1: right, in front
  addPointAtPixel(cloud, camera, T, 10, 20, 12.0);  // 2: behind point 0
  addPointAtPixel(cloud, camera, T, 11, 21, 12.0);  // 3: beside point 0's pixel, hidden by its splat
  addPointAtPixel(cloud, camera, T, 40, 40, 12.0);  // 4: nothing in front
  cloud.points.push_back((T.inverse() * Eigen::Vector3d(0, 0, -5)).cast<float>());  // 5: behind the camera
  cloud.intensity.push_back(0);
  const PointColours colours = colourisePoints(cloud, twoColourImage(camera), camera, T);
  ASSERT_EQ(colours.rgb.size(), cloud.size());
  EXPECT_EQ(colours.visible, (std::vector<std::uint8_t>{1, 1, 0, 0, 1, 0}));
  EXPECT_EQ(colours.visible_count, 3u);
  using RGB = std::array<std::uint8_t, 3>;
  EXPECT_EQ(colours.rgb[0], (RGB{200, 10, 0}));
  EXPECT_EQ(colours.rgb[1], (RGB{0, 10, 200}));
  EXPECT_EQ(colours.rgb[2], (RGB{128, 128, 128}));
  EXPECT_EQ(colours.rgb[3], (RGB{128, 128, 128}));
  EXPECT_EQ(colours.rgb[5], (RGB{128, 128, 128}));
}

TEST(Colourise, SamplesBetweenPixelsBilinearly) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  ImageU8 grey(camera.width(), camera.height(), 1);
  for (int y = 0; y < grey.height; ++y)
    for (int x = 0; x < grey.width; ++x) grey.at(x, y) = std::uint8_t(2 * x);
  PointCloud cloud;
  addPointAtPixel(cloud, camera, T, 20.25, 7, 5.0);
  const PointColours colours = colourisePoints(cloud, grey, camera, T);
  ASSERT_EQ(colours.visible_count, 1u);
  EXPECT_EQ(colours.rgb[0], (std::array<std::uint8_t, 3>{41, 41, 41}));  // 2 * 20.25 = 40.5, rounded
}
