// End to end: raves-calib evaluate reproduces hand-computed pose errors, writes the documented JSON keys, measures
// the checkerboard NRE and the targetless scores on a simulated pair; --quiet and --verbose work after any
// subcommand.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "raves/core/transform.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/sim/case_writer.hpp"
#include "test_support.hpp"

namespace raves {
namespace {

using test::CliRun;
using test::runCli;

nlohmann::json readJson(const std::filesystem::path& path) { return nlohmann::json::parse(std::ifstream(path)); }

TEST(EvaluateCli, HandComputedPoseErrors) {
  const auto dir = test::scratchDir();
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = fromRollPitchYaw({0.1, -0.2, 1.5});
  truth.translation() = Eigen::Vector3d(0.1, 0.2, -0.3);
  Eigen::Isometry3d estimate = truth;
  estimate.linear() = Eigen::AngleAxisd(2.0 * kDegToRad, Eigen::Vector3d::UnitY()).toRotationMatrix() * truth.rotation();
  estimate.translation() += Eigen::Vector3d(0.03, -0.04, 0.0);
  writeExtrinsicJson(dir / "gt.json", truth);
  writeExtrinsicJson(dir / "est.json", estimate);
  const CliRun run = runCli("evaluate --extrinsic " + (dir / "est.json").string() + " --ground-truth " +
                            (dir / "gt.json").string() + " --json " + (dir / "e.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("rotation error:    2.0000 deg (roll 0.0000, pitch 2.0000, yaw "), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("translation error: 5.00 cm (x 3.00, y -4.00, z 0.00, camera frame)"), std::string::npos)
      << run.output;
  const auto j = readJson(dir / "e.json");
  EXPECT_NEAR(j["rotation_error_deg"].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(j["rotation_error_rpy_deg"][1].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(j["translation_error_m"].get<double>(), 0.05, 1e-12);
  EXPECT_NEAR(j["translation_error_xyz_m"][1].get<double>(), -0.04, 1e-12);
  EXPECT_FALSE(j.contains("nre_px"));
}

TEST(EvaluateCli, CheckerboardAndTargetlessOnASimulatedPair) {
  const auto dir = test::scratchDir();
  sim::SimulationOptions o;
  o.scene = sim::SceneKind::Indoor;
  o.checkerboard = true;
  o.lidar = sim::LidarKind::Vlp16;
  o.image_scale = 0.75;
  o.seed = 1;
  const sim::SimulatedCase c = sim::simulate(o);
  sim::writeSimulatedCase(c, dir);
  Eigen::Isometry3d off = c.T_camera_lidar;
  off.linear() = Eigen::AngleAxisd(1.0 * kDegToRad, Eigen::Vector3d::UnitX()).toRotationMatrix() * off.rotation();
  writeExtrinsicJson(dir / "off.json", off);
  const std::string board = std::to_string(c.checkerboard->inner_cols) + "x" +
                            std::to_string(c.checkerboard->inner_rows) + ":" + std::to_string(c.checkerboard->square);
  const std::string pair = " --cloud " + (dir / "cloud.pcd").string() + " --image " + (dir / "image.png").string() +
                           " --camera " + (dir / "camera.yaml").string() + " --checkerboard " + board;
  for (const char* name : {"ground_truth", "off"}) {
    const CliRun run = runCli("evaluate --extrinsic " + (dir / (std::string(name) + ".json")).string() +
                              " --ground-truth " + (dir / "ground_truth.json").string() + pair + " --json " +
                              (dir / (std::string(name) + "_eval.json")).string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("NRE:"), std::string::npos) << run.output;
  }
  const auto truth = readJson(dir / "ground_truth_eval.json"), rotated = readJson(dir / "off_eval.json");
  for (const char* key : {"rotation_error_deg", "translation_error_m", "nre_px", "mean_reprojection_px",
                          "edge_alignment", "mutual_information_bits"})
    EXPECT_TRUE(truth.contains(key)) << key;
  EXPECT_NEAR(truth["rotation_error_deg"].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(rotated["rotation_error_deg"].get<double>(), 1.0, 1e-6);
  EXPECT_LT(truth["nre_px"].get<double>(), 0.5 * rotated["nre_px"].get<double>());
  EXPECT_GT(truth["edge_alignment"].get<double>(), rotated["edge_alignment"].get<double>());
  // The scores of the ground truth are reported beside those of the extrinsic under test.
  EXPECT_DOUBLE_EQ(rotated["ground_truth_scores"]["edge_alignment"].get<double>(),
                   truth["edge_alignment"].get<double>());

  // Far off, the board is not where the extrinsic puts it: the pose errors are still measured and the NRE is
  // reported as not measurable, with the reason.
  Eigen::Isometry3d far = c.T_camera_lidar;
  far.linear() = Eigen::AngleAxisd(90.0 * kDegToRad, Eigen::Vector3d::UnitY()).toRotationMatrix() * far.rotation();
  writeExtrinsicJson(dir / "far.json", far);
  const CliRun run = runCli("evaluate --extrinsic " + (dir / "far.json").string() + " --ground-truth " +
                            (dir / "ground_truth.json").string() + pair + " --json " + (dir / "far_eval.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("NRE not measured"), std::string::npos) << run.output;
  const auto far_eval = readJson(dir / "far_eval.json");
  EXPECT_NEAR(far_eval["rotation_error_deg"].get<double>(), 90.0, 1e-6);
  EXPECT_FALSE(far_eval.contains("nre_px"));
  EXPECT_TRUE(far_eval.contains("nre_error"));
}

TEST(EvaluateCli, OneLineErrors) {
  const auto dir = test::scratchDir();
  writeExtrinsicJson(dir / "e.json", Eigen::Isometry3d::Identity());
  CliRun run = runCli("evaluate --extrinsic " + (dir / "e.json").string());
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("nothing to measure it against"), std::string::npos) << run.output;
  run = runCli("evaluate --extrinsic " + (dir / "e.json").string() + " --ground-truth " + (dir / "e.json").string() +
               " --checkerboard 8x6");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("--checkerboard: needs --cloud"), std::string::npos) << run.output;
}

TEST(Cli, QuietAndVerboseAfterAnySubcommand) {
  const auto dir = test::scratchDir();
  writeExtrinsicJson(dir / "e.json", Eigen::Isometry3d::Identity());
  const std::string e = (dir / "e.json").string();
  const std::string evaluate = "evaluate --extrinsic " + e + " --ground-truth " + e;
  const CliRun normal = runCli(evaluate);
  EXPECT_NE(normal.output.find("rotation error"), std::string::npos) << normal.output;
  EXPECT_EQ(runCli(evaluate + " --quiet").output, "");
  EXPECT_EQ(runCli("-q " + evaluate).output, "");
  const CliRun verbose = runCli(evaluate + " --verbose");
  EXPECT_EQ(verbose.exit_code, 0) << verbose.output;
  EXPECT_GT(verbose.output.size(), normal.output.size()) << verbose.output;
  // info's listing is its result, so it prints under --quiet too; the flags are accepted after it.
  EXPECT_EQ(runCli("info " + e + " --quiet").exit_code, 0);
  EXPECT_EQ(runCli("info " + e + " --verbose").exit_code, 0);
  // Errors still print under --quiet.
  const CliRun error = runCli("evaluate --quiet --extrinsic " + (dir / "missing.json").string() + " --ground-truth " + e);
  EXPECT_NE(error.exit_code, 0);
  EXPECT_NE(error.output.find("missing.json"), std::string::npos) << error.output;
}

}  // namespace
}  // namespace raves
