#include <gtest/gtest.h>

#include "io_test_helpers.hpp"
#include "raves/io/camera_io.hpp"
#include "test_support.hpp"

using namespace raves;
using raves::test::expectInputError;
using raves::test::writeText;

namespace {
const std::string kRosYaml = R"(image_width: 640
image_height: 480
camera_name: front
camera_matrix:
  rows: 3
  cols: 3
  data: [500.5, 0, 320.25, 0, 501.5, 240.75, 0, 0, 1]
distortion_model: MODEL
distortion_coefficients:
  rows: 1
  cols: 5
  data: [COEFFS]
rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}
)";
std::string rosYaml(const std::string& model, const std::string& coeffs) {
  std::string s = kRosYaml;
  s.replace(s.find("MODEL"), 5, model);
  s.replace(s.find("COEFFS"), 6, coeffs);
  return s;
}
void expectK(const Eigen::Matrix3d& K) {
  EXPECT_EQ(K(0, 0), 500.5);
  EXPECT_EQ(K(1, 1), 501.5);
  EXPECT_EQ(K(0, 2), 320.25);
  EXPECT_EQ(K(1, 2), 240.75);
}
}  // namespace

TEST(CameraIo, RosCameraInfoModels) {
  const auto dir = test::scratchDir();
  auto cam = readCamera(writeText(dir / "pb.yaml", rosYaml("plumb_bob", "-0.25, 0.125, 0.001, -0.002, 0.03")));
  auto* pin = dynamic_cast<PinholeCamera*>(cam.get());
  ASSERT_NE(pin, nullptr);
  EXPECT_EQ(pin->width(), 640);
  EXPECT_EQ(pin->height(), 480);
  expectK(pin->K());
  EXPECT_EQ(pin->distortion(), (std::vector<double>{-0.25, 0.125, 0.001, -0.002, 0.03}));

  cam = readCamera(writeText(dir / "rp.yaml", rosYaml("rational_polynomial", "1, 2, 3, 4, 5, 6, 7, 8")));
  pin = dynamic_cast<PinholeCamera*>(cam.get());
  ASSERT_NE(pin, nullptr);
  EXPECT_EQ(pin->distortion(), (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8}));

  cam = readCamera(writeText(dir / "eq.yaml", rosYaml("equidistant", "0.1, -0.01, 0.001, -0.0001")));
  auto* fish = dynamic_cast<FisheyeCamera*>(cam.get());
  ASSERT_NE(fish, nullptr);
  expectK(fish->K());
  EXPECT_EQ(fish->distortion(), (std::vector<double>{0.1, -0.01, 0.001, -0.0001}));

  expectInputError([&] { readCamera(writeText(dir / "u.yaml", rosYaml("double_sphere", "1, 2"))); },
                   "unknown distortion model 'double_sphere'");
  expectInputError([&] { readCamera(dir / "pb.yaml", ImageSize{1280, 720}); }, "640x480 image, not 1280x720");
  EXPECT_EQ(readCamera(dir / "pb.yaml", ImageSize{640, 480})->width(), 640);
}

TEST(CameraIo, OpenCvFileStorage) {
  const auto dir = test::scratchDir();
  const auto path = writeText(dir / "cv.yaml", R"(%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 500.5, 0., 320.25, 0., 501.5, 240.75, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.25, 0.125, 0.001, -0.002, 0. ]
)");
  const auto cam = readCamera(path);
  const auto* pin = dynamic_cast<const PinholeCamera*>(cam.get());
  ASSERT_NE(pin, nullptr);
  expectK(pin->K());
  EXPECT_EQ(pin->distortion(), (std::vector<double>{-0.25, 0.125, 0.001, -0.002, 0.0}));
  expectInputError([&] { readCamera(writeText(dir / "bad.yaml", "%YAML:1.0\n---\nfoo: [1, 2\n")); }, "OpenCV");
}

TEST(CameraIo, PlainJsonAndKittiText) {
  const auto dir = test::scratchDir();
  const auto json = R"({"model": "pinhole", "width": 640, "height": 480,
    "K": [[500.5, 0, 320.25], [0, 501.5, 240.75], [0, 0, 1]], "distortion_model": "radtan", "D": [0.1, 0, 0, 0, 0]})";
  const auto cam = readCamera(writeText(dir / "c.json", json));
  expectK(dynamic_cast<const PinholeCamera&>(*cam).K());
  EXPECT_EQ(cameraFromJsonText(json)->height(), 480);
  expectInputError([] { cameraFromJsonText(R"({"model": "orthographic", "width": 1, "height": 1, "K": [1,0,0,0,1,0,0,0,1]})"); },
                   "unknown camera model");
  expectInputError([] { cameraFromJsonText("{\"K\": [1, 2]}"); }, "9 values");
  expectInputError([] { cameraFromJsonText("{nope"); }, "invalid JSON");

  const auto kitti = writeText(dir / "kitti.txt", "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n"
                                                   "P2: 500.5 0 320.25 44 0 501.5 240.75 0.2 0 0 1 0.003\n"
                                                   "Tr_velo_to_cam: 0 -1 0 0 0 0 -1 0 1 0 0 0\n");
  expectInputError([&] { readCamera(kitti); }, "no image size");
  const auto k = readCamera(kitti, ImageSize{1242, 375});
  expectK(dynamic_cast<const PinholeCamera&>(*k).K());
  EXPECT_EQ(k->width(), 1242);
  expectInputError([&] { readCamera(dir / "nothing.yaml"); }, "no such file");
  expectInputError([&] { readCamera(writeText(dir / "other.yaml", "a: 1\n")); }, "not a camera file");
}

TEST(CameraIo, CameraInfoRoundTripEveryModel) {
  const auto dir = test::scratchDir();
  const std::vector<std::shared_ptr<CameraModel>> cameras = {
      std::make_shared<PinholeCamera>(640, 480, 500.5, 501.5, 320.25, 240.75, std::vector<double>{-0.2, 0.1, 1e-3, -2e-3, 0.01}),
      std::make_shared<PinholeCamera>(640, 480, 500.5, 501.5, 320.25, 240.75, std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8}),
      std::make_shared<PinholeCamera>(320, 240, 250, 250, 160, 120),
      std::make_shared<FisheyeCamera>(800, 800, 300, 300, 400, 400, std::vector<double>{0.1, -0.01, 1e-3, -1e-4}),
      std::make_shared<EquirectangularCamera>(2048, 1024)};
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const auto path = dir / ("cam" + std::to_string(i) + ".yaml");
    writeCameraInfoYaml(path, *cameras[i]);
    const auto back = readCamera(path);
    ASSERT_EQ(back->name(), cameras[i]->name()) << i;
    EXPECT_EQ(back->width(), cameras[i]->width());
    EXPECT_EQ(back->height(), cameras[i]->height());
    // Same projection everywhere (so K and the coefficients survived).
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.3, -0.2, 1.0), Eigen::Vector3d(-0.5, 0.4, 2.0)}) {
      const auto a = cameras[i]->project(p), b = back->project(p);
      ASSERT_EQ(a.has_value(), b.has_value());
      if (a) {
        EXPECT_LT((*a - *b).norm(), 1e-9) << i;
      }
    }
  }
}

TEST(CameraIo, ImageSizeCheck) {
  const PinholeCamera cam(640, 480, 500, 500, 320, 240);
  EXPECT_NO_THROW(checkImageMatchesCamera("img.png", {640, 480}, cam));
  expectInputError([&] { checkImageMatchesCamera("img.png", {1280, 720}, cam); },
                   "img.png: the image is 1280x720 but the camera intrinsics are for 640x480");
}
