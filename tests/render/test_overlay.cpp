#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "raves/render/overlay.hpp"
#include "render_test_util.hpp"

using namespace raves;
using raves::test::addPointAtPixel;

namespace {

cv::Vec3b turbo(int level) {
  cv::Mat one(1, 1, CV_8U, cv::Scalar(level)), colour;
  cv::applyColorMap(one, colour, cv::COLORMAP_TURBO);
  return colour.at<cv::Vec3b>(0);
}

cv::Vec3b pixel(const ImageU8& image, int x, int y) { return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)}; }

}  // namespace

TEST(Overlay, DrawsEachPointAtItsPixelAndNothingElse) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  addPointAtPixel(cloud, camera, T, 10.2, 30.3, 4.0);
  addPointAtPixel(cloud, camera, T, 50, 5, 9.0);
  const ImageU8 grey(camera.width(), camera.height(), 1, 40);
  OverlayOptions options;
  options.dot_radius = 0;
  const ImageU8 out = drawOverlay(grey, cloud, camera, T, options);
  ASSERT_EQ(out.channels, 3);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const bool dot = (x == 10 && y == 30) || (x == 50 && y == 5);
      if (!dot) {
        EXPECT_EQ(pixel(out, x, y), cv::Vec3b(40, 40, 40)) << x << "," << y;
      }
    }
  EXPECT_EQ(pixel(out, 10, 30), turbo(255));  // the nearest point takes the hot end of the colormap
  EXPECT_EQ(pixel(out, 50, 5), turbo(0));
}

TEST(Overlay, NearPointsAreDrawnOverFarOnes) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  addPointAtPixel(cloud, camera, T, 20, 20, 3.0);   // near, listed first
  addPointAtPixel(cloud, camera, T, 20, 20, 30.0);  // far, same pixel
  const ImageU8 black(camera.width(), camera.height(), 3, 0);
  OverlayOptions options;
  options.dot_radius = 1;
  const ImageU8 out = drawOverlay(black, cloud, camera, T, options);
  for (const auto& [x, y] : {std::pair{20, 20}, {19, 20}, {21, 20}, {20, 19}, {20, 21}})
    EXPECT_EQ(pixel(out, x, y), turbo(255)) << x << "," << y;
  EXPECT_EQ(pixel(out, 21, 21), cv::Vec3b(0, 0, 0));  // radius 1 is a plus, not a square
}

TEST(Overlay, ColoursByIntensityWhenAsked) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  addPointAtPixel(cloud, camera, T, 5, 5, 3.0, 10.0f);   // near but dark
  addPointAtPixel(cloud, camera, T, 9, 5, 30.0, 90.0f);  // far but bright
  const ImageU8 black(camera.width(), camera.height(), 3, 0);
  OverlayOptions options;
  options.dot_radius = 0;
  options.colour = OverlayColour::Intensity;
  const ImageU8 out = drawOverlay(black, cloud, camera, T, options);
  EXPECT_EQ(pixel(out, 5, 5), turbo(0));
  EXPECT_EQ(pixel(out, 9, 5), turbo(255));
}

TEST(Overlay, RejectsAnImageOfAnotherSize) {
  const PinholeCamera camera = test::smallPinhole();
  EXPECT_THROW(drawOverlay(ImageU8(10, 10, 3), PointCloud{}, camera, Eigen::Isometry3d::Identity()), std::invalid_argument);
}
