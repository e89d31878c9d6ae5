// `calibrate --pair`: two simulated scenes of one rig (the second simulated with the first's drawn extrinsic)
// calibrated together, the result checked against the ground truth; a bad --pair fails with one line naming it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "raves/core/transform.hpp"
#include "raves/io/calibration_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "test_support.hpp"

namespace raves {
namespace {

namespace fs = std::filesystem;

// A small dense Livox-like scene: half-size image, 1 s of integration.
void simulateScene(const fs::path& dir, const std::string& scene, int seed, const std::string& extrinsic) {
  const auto run = test::runCli("--quiet simulate --scene " + scene + " --lidar livox-avia --integration 1 "
                                "--image-scale 0.5 --seed " + std::to_string(seed) + " " + extrinsic +
                                " --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
}

std::string pairArgument(const fs::path& scene) {
  return "--pair " + (scene / "cloud.pcd").string() + "," + (scene / "image.png").string();
}

TEST(PairCli, TwoScenesOfOneRigGiveOneExtrinsic) {
  const auto dir = test::scratchDir();
  simulateScene(dir / "a", "outdoor", 31, "--random-extrinsic");
  simulateScene(dir / "b", "indoor", 32, "--extrinsic " + (dir / "a" / "ground_truth.json").string());
  const Eigen::Isometry3d truth = readExtrinsic(dir / "a" / "ground_truth.json");
  ASSERT_TRUE(readExtrinsic(dir / "b" / "ground_truth.json").isApprox(truth, 1e-9)) << "one rig";

  const auto run =
      test::runCli("--quiet calibrate " + pairArgument(dir / "a") + " " + pairArgument(dir / "b") + " --camera " +
                   (dir / "a" / "camera.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const CalibrationResult r = readCalibration(dir / "out" / "calibration.json");
  EXPECT_TRUE(r.ok) << r.failure_reason;
  const double rotation_deg = rotationAngleDeg(r.T_camera_lidar.rotation() * truth.rotation().transpose());
  const double translation_m = (r.T_camera_lidar.translation() - truth.translation()).norm();
  EXPECT_LT(rotation_deg, 0.5);    // measured 0.055 deg
  EXPECT_LT(translation_m, 0.05);  // measured 0.7 cm
  EXPECT_EQ(r.statistics.at("pair_count"), 2.0);
  EXPECT_GT(r.statistics.at("alignment_score_pair1"), 0.0);
  EXPECT_GT(r.statistics.at("alignment_score_pair2"), 0.0);
  for (const char* file : {"overlay_refined.png", "overlay_refined_pair2.png", "contribution_heatmap_pair2.png",
                           "colourised_pair2.ply"})
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / file)) << file;
}

TEST(PairCli, ABadPairIsOneLineNamingIt) {
  const auto dir = test::scratchDir();
  const auto no_comma = test::runCli("calibrate --pair cloud.pcd --camera c.yaml --out " + (dir / "o").string());
  EXPECT_NE(no_comma.exit_code, 0);
  EXPECT_EQ(no_comma.output, "raves-calib: error: cloud.pcd: a --pair is CLOUD,IMAGE (a point cloud and the image "
                             "taken with it)\n");
  const std::string missing = (dir / "missing.pcd").string();
  const auto no_cloud =
      test::runCli("calibrate --pair " + missing + ",image.png --camera c.yaml --out " + (dir / "o").string());
  EXPECT_NE(no_cloud.exit_code, 0);
  EXPECT_EQ(no_cloud.output.rfind("raves-calib: error: " + missing + ": ", 0), 0u) << no_cloud.output;
  EXPECT_EQ(std::count(no_cloud.output.begin(), no_cloud.output.end(), '\n'), 1) << no_cloud.output;
  const auto with_cloud = test::runCli("calibrate --pair a.pcd,b.png --cloud a.pcd --camera c.yaml --out o");
  EXPECT_NE(with_cloud.exit_code, 0) << "--pair excludes --cloud";
}

}  // namespace
}  // namespace raves
