// The renderer's interpolated bearings agree with the camera models: reprojected, they land on the pixel
// they were asked for within a hundredth of a pixel, over the whole image and between pixel centres.
#include <gtest/gtest.h>

#include "raves/sim/bearing_grid.hpp"
#include "raves/sim/camera_sim.hpp"

namespace raves::sim {
namespace {

TEST(BearingGrid, ReprojectsOntoThePixelForEveryCamera) {
  for (CameraKind kind : {CameraKind::Pinhole, CameraKind::Fullframe, CameraKind::Fisheye}) {
    const auto camera = makeCamera(kind, kind == CameraKind::Fullframe ? 0.25 : 1.0);
    const BearingGrid grid(*camera);
    double worst = 0;
    int compared = 0, without = 0;
    for (double y = -0.25; y < camera->height(); y += 3.37)
      for (double x = -0.25; x < camera->width(); x += 2.91) {
        const auto exact = camera->unproject(Eigen::Vector2d(x, y));
        const auto b = grid(x, y);
        ASSERT_EQ(exact.has_value(), b.has_value()) << cameraKindName(kind) << " at " << x << ", " << y;
        if (!b) {
          ++without;
          continue;
        }
        EXPECT_NEAR(b->norm(), 1.0f, 1e-5f);
        const auto px = camera->project(b->cast<double>());
        ASSERT_TRUE(px);
        worst = std::max(worst, (*px - Eigen::Vector2d(x, y)).norm());
        ++compared;
      }
    EXPECT_GT(compared, 10000) << cameraKindName(kind);
    EXPECT_LT(worst, 0.01) << cameraKindName(kind);
    if (kind == CameraKind::Fisheye) {
      EXPECT_GT(without, 100);  // the corners outside the image circle
    }
  }
}

}  // namespace
}  // namespace raves::sim
