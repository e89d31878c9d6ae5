#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "raves/io/extrinsic_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "render_test_util.hpp"
#include "test_support.hpp"

using namespace raves;
namespace fs = std::filesystem;

namespace {

const char* kCameraJson =
    R"({"model": "pinhole", "width": 64, "height": 48, "K": [[50, 0, 31.5], [0, 50, 23.5], [0, 0, 1]],
        "distortion_model": "none", "D": []})";

struct Inputs {
  fs::path cloud, image, camera, extrinsic;
};

// A plane of points on every other pixel of a 64x48 camera, a grey image, and the files the command reads.
Inputs writeInputs(const fs::path& dir) {
  const PinholeCamera camera = test::smallPinhole();
  const Eigen::Isometry3d T = test::testPose();
  PointCloud cloud;
  for (int y = 0; y < camera.height(); y += 2)
    for (int x = 0; x < camera.width(); x += 2) test::addPointAtPixel(cloud, camera, T, x, y, 4.0 + 0.05 * x, 80.0f);
  Inputs in{dir / "cloud.pcd", dir / "image.png", dir / "camera.json", dir / "extrinsic.json"};
  writePcd(in.cloud, cloud);
  writeImage(in.image, ImageU8(camera.width(), camera.height(), 3, 60));
  std::ofstream(in.camera) << kCameraJson;
  writeExtrinsicJson(in.extrinsic, T);
  return in;
}

struct CommandResult {
  int exit_code;
  std::string stderr_text;
};

CommandResult project(const Inputs& in, const fs::path& out, const std::string& extra = "") {
  const fs::path err = out.parent_path() / "stderr.txt";
  const std::string command = test::cliPath().string() + " project --cloud " + in.cloud.string() + " --image " +
                              in.image.string() + " --camera " + in.camera.string() + " --extrinsic " +
                              in.extrinsic.string() + " --out " + out.string() + " " + extra + " 2>" + err.string() +
                              " >/dev/null";
  const int status = std::system(command.c_str());
  std::stringstream text;
  text << std::ifstream(err).rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

}  // namespace

TEST(ProjectCommand, WritesOverlayIntensityImageAndColouredCloud) {
  const fs::path dir = test::scratchDir();
  const Inputs in = writeInputs(dir);
  const CommandResult run = project(in, dir / "out", "--colour intensity --dot-radius 0");
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;

  const ImageU8 overlay = readImage(dir / "out" / "overlay.png");
  ASSERT_EQ(overlay.width, 64);
  ASSERT_EQ(overlay.channels, 3);
  EXPECT_NE(overlay.at(10, 20, 0), 60);  // a point's pixel is painted
  EXPECT_EQ(overlay.at(11, 21, 0), 60);  // the pixels between are not
  const ImageU8 intensity = readImage(dir / "out" / "lidar_intensity.png");
  EXPECT_GT(intensity.at(10, 20), 0);
  const PointCloud coloured = readPointCloud(dir / "out" / "colourised.ply");
  EXPECT_EQ(coloured.size(), std::size_t(32 * 24));
}

TEST(ProjectCommand, BadInputFailsWithOneLineNamingTheFile) {
  const fs::path dir = test::scratchDir();
  Inputs in = writeInputs(dir);
  std::ofstream(dir / "garbage.json") << "{\"not\": \"an extrinsic\"}";
  in.extrinsic = dir / "garbage.json";
  const CommandResult bad_extrinsic = project(in, dir / "out");
  EXPECT_NE(bad_extrinsic.exit_code, 0);
  EXPECT_NE(bad_extrinsic.stderr_text.find("garbage.json"), std::string::npos) << bad_extrinsic.stderr_text;
  EXPECT_EQ(std::count(bad_extrinsic.stderr_text.begin(), bad_extrinsic.stderr_text.end(), '\n'), 1)
      << bad_extrinsic.stderr_text;

  const CommandResult bad_colour = project(writeInputs(dir), dir / "out", "--colour rainbow");
  EXPECT_NE(bad_colour.exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "out" / "overlay.png"));
}
