#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"
#include "raves/render/undistort.hpp"

using namespace raves;

namespace {

constexpr double kSquare = 0.1;  // checkerboard square, in normalised (undistorted) image coordinates

// What `camera` sees of a checkerboard drawn on the plane z = 1: each pixel averages 3x3 sub-pixel samples
// through the model's own unprojection, so the image is independent of the projection under test.
ImageU8 checkerboardSeenBy(const CameraModel& camera) {
  ImageU8 image(camera.width(), camera.height(), 1);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      double sum = 0;
      for (int sy = -1; sy <= 1; ++sy)
        for (int sx = -1; sx <= 1; ++sx) {
          const auto bearing = camera.unproject({x + sx / 3.0, y + sy / 3.0});
          if (!bearing || bearing->z() <= 0) continue;
          const long cell = long(std::floor(bearing->x() / bearing->z() / kSquare)) +
                            long(std::floor(bearing->y() / bearing->z() / kSquare));
          sum += (cell % 2 == 0) ? 220 : 30;
        }
      image.at(x, y) = std::uint8_t(std::lround(sum / 9));
    }
  return image;
}

// Every board corner in the undistorted image is found (sub-pixel) where the target pinhole puts it.
void expectCornersWhereTargetSays(const CameraModel& source, const UndistortedImage& undistorted, int min_corners) {
  cv::Mat grey = asMat(undistorted.image);
  const int margin = 12;
  int checked = 0;
  for (int i = -40; i <= 40; ++i)
    for (int j = -40; j <= 40; ++j) {
      const Eigen::Vector3d corner(i * kSquare, j * kSquare, 1.0);
      const auto expected = undistorted.camera.project(corner);
      if (!expected || !undistorted.camera.inImage(*expected, margin)) continue;
      // Only where the whole search window comes from inside the source image.
      bool inside = true;
      for (int dy = -margin; dy <= margin && inside; dy += margin)
        for (int dx = -margin; dx <= margin && inside; dx += margin) {
          const auto bearing = undistorted.camera.unproject(*expected + Eigen::Vector2d(dx, dy));
          const auto src = bearing ? source.project(*bearing) : std::nullopt;
          inside = src && source.inImage(*src, 1.0);
        }
      if (!inside) continue;
      std::vector<cv::Point2f> found{cv::Point2f(float(expected->x() + 1.2), float(expected->y() - 0.9))};
      cv::cornerSubPix(grey, found, cv::Size(5, 5), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
      EXPECT_NEAR(found[0].x, expected->x(), 0.5) << "corner " << i << "," << j;
      EXPECT_NEAR(found[0].y, expected->y(), 0.5) << "corner " << i << "," << j;
      ++checked;
    }
  EXPECT_GE(checked, min_corners);
}

}  // namespace

TEST(Undistort, RadialTangentialCornersLandWhereThePinholeSays) {
  // The strong barrel distortion of a wide-angle camera (the LCE-Calib rig's coefficients).
  const PinholeCamera source(480, 270, 300, 300, 241.3, 133.8, {-0.4398, 0.2329, -0.0011, 0.00020984, -0.073});
  const UndistortedImage out = undistortImage(checkerboardSeenBy(source), source, undistortedCamera(source));
  EXPECT_FALSE(out.camera.hasDistortion());
  EXPECT_NEAR(out.camera.K()(0, 2), 241.3, 1e-12);
  expectCornersWhereTargetSays(source, out, 40);
}

TEST(Undistort, RadialTangentialAgreesWithOpenCV) {
  const PinholeCamera source(480, 270, 300, 300, 241.3, 133.8, {-0.4398, 0.2329, -0.0011, 0.00020984, -0.073});
  const ImageU8 image = checkerboardSeenBy(source);
  const UndistortedImage ours = undistortImage(image, source, undistortedCamera(source));
  const cv::Matx33d K(300, 0, 241.3, 0, 300, 133.8, 0, 0, 1);
  cv::Mat reference;
  cv::undistort(asMat(image), reference, K, cv::Mat(source.distortion()), K);
  // Compare away from the border, where OpenCV's fixed-point maps and ours agree up to interpolation.
  const cv::Rect interior(40, 30, 400, 210);
  cv::Mat difference;
  cv::absdiff(asMat(ours.image)(interior), reference(interior), difference);
  EXPECT_LT(cv::mean(difference)[0], 1.0);
}

TEST(Undistort, FisheyeCornersLandWhereThePinholeSays) {
  const FisheyeCamera source(480, 270, 180, 180, 239.5, 134.5, {0.08, -0.02, 0.004, -0.001});
  const UndistortedImage out = undistortImage(checkerboardSeenBy(source), source, undistortedCamera(source, 480, 270, 150));
  EXPECT_NEAR(out.camera.K()(0, 0), 150, 1e-12);
  expectCornersWhereTargetSays(source, out, 40);
}

TEST(Undistort, ChosenSizeKeepsThePrincipalPointCentred) {
  const PinholeCamera source(400, 300, 250, 260, 210, 140, {0.1, 0.01, 0, 0, 0});
  const PinholeCamera target = undistortedCamera(source, 600, 400);
  EXPECT_EQ(target.width(), 600);
  EXPECT_NEAR(target.K()(0, 2), 310, 1e-12);
  EXPECT_NEAR(target.K()(1, 2), 190, 1e-12);
  EXPECT_NEAR(target.K()(1, 1), 260, 1e-12);
  EXPECT_THROW(undistortedCamera(EquirectangularCamera(200, 100)), std::invalid_argument);
  EXPECT_THROW(undistortImage(ImageU8(10, 10), source, target), std::invalid_argument);
}
