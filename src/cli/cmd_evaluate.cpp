#include <spdlog/spdlog.h>

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "raves/core/error.hpp"
#include "raves/eval/pose_error.hpp"
#include "raves/io/extrinsic_io.hpp"

namespace raves::cli {

namespace {

struct EvaluateArgs {
  std::string extrinsic, ground_truth, json;
};

void run(const EvaluateArgs& args) {
  if (args.ground_truth.empty())
    throw InputError("--ground-truth", "needed: the checkerboard and targetless measures are not in this build yet");
  const PoseError e = poseError(readExtrinsic(args.extrinsic), readExtrinsic(args.ground_truth));
  spdlog::info("rotation error:    {:.4f} deg (roll {:.4f}, pitch {:.4f}, yaw {:.4f})", e.rotation_deg,
               e.rotation_rpy_deg.x(), e.rotation_rpy_deg.y(), e.rotation_rpy_deg.z());
  spdlog::info("translation error: {:.2f} cm (x {:.2f}, y {:.2f}, z {:.2f}, camera frame)", 100 * e.translation_m,
               100 * e.translation_xyz_m.x(), 100 * e.translation_xyz_m.y(), 100 * e.translation_xyz_m.z());
  if (!args.json.empty()) {
    const nlohmann::json j{{"rotation_error_deg", e.rotation_deg},
                           {"rotation_error_rpy_deg", {e.rotation_rpy_deg.x(), e.rotation_rpy_deg.y(), e.rotation_rpy_deg.z()}},
                           {"translation_error_m", e.translation_m},
                           {"translation_error_xyz_m",
                            {e.translation_xyz_m.x(), e.translation_xyz_m.y(), e.translation_xyz_m.z()}}};
    std::ofstream out(args.json);
    if (!(out << j.dump(2) << "\n")) throw InputError(args.json, "cannot write");
  }
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  auto* cmd = app.add_subcommand("evaluate", "Measure an extrinsic: errors against a ground truth "
                                             "(checkerboard NRE and targetless scores are coming)");
  cmd->add_option("--extrinsic", args->extrinsic, "The extrinsic to evaluate (calibration.json or any extrinsic file)")
      ->required();
  cmd->add_option("--ground-truth", args->ground_truth, "The true T_camera_lidar (any extrinsic file)");
  cmd->add_option("--json", args->json, "Also write the errors to this JSON file");
  cmd->callback([args] { run(*args); });
}

}  // namespace raves::cli
