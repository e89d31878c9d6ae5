#include <gtest/gtest.h>

#include "raves/core/error.hpp"
#include "raves/sim/camera_sim.hpp"

using namespace raves;
using namespace raves::sim;

TEST(CameraSim, AWidthBeyondTheScaleRangeStillGivesThatWidth) {
  // 24 megapixels of the 1280 x 720 pinhole: 5.1 times its width, more than --image-scale allows.
  const auto camera = makeCamera(CameraKind::Pinhole, 1.0, 6532);
  EXPECT_EQ(camera->width(), 6532);
  EXPECT_EQ(camera->height(), 3674);
}

TEST(CameraSim, OutOfRangeSizesNameTheirOption) {
  try {
    makeCamera(CameraKind::Pinhole, 1.0, 20000);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--width: must be in [1, 10240] for this camera");
  }
  EXPECT_THROW(makeCamera(CameraKind::Pinhole, 5.0), InputError);
  EXPECT_NO_THROW(makeCamera(CameraKind::Fullframe, 0.25));
}
