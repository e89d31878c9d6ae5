#include <spdlog/spdlog.h>

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "raves/core/error.hpp"
#include "raves/eval/checkerboard_evaluation.hpp"
#include "raves/eval/pose_error.hpp"
#include "raves/eval/targetless_score.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"

namespace raves::cli {

namespace {

struct EvaluateArgs {
  std::string extrinsic, ground_truth, json;
  std::vector<std::string> clouds;
  std::string image, camera, checkerboard, board_size;
};

void addPoseError(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth, nlohmann::json& out) {
  const PoseError e = poseError(estimate, truth);
  spdlog::info("rotation error:    {:.4f} deg (roll {:.4f}, pitch {:.4f}, yaw {:.4f})", e.rotation_deg,
               e.rotation_rpy_deg.x(), e.rotation_rpy_deg.y(), e.rotation_rpy_deg.z());
  spdlog::info("translation error: {:.2f} cm (x {:.2f}, y {:.2f}, z {:.2f}, camera frame)", 100 * e.translation_m,
               100 * e.translation_xyz_m.x(), 100 * e.translation_xyz_m.y(), 100 * e.translation_xyz_m.z());
  out["rotation_error_deg"] = e.rotation_deg;
  out["rotation_error_rpy_deg"] = {e.rotation_rpy_deg.x(), e.rotation_rpy_deg.y(), e.rotation_rpy_deg.z()};
  out["translation_error_m"] = e.translation_m;
  out["translation_error_xyz_m"] = {e.translation_xyz_m.x(), e.translation_xyz_m.y(), e.translation_xyz_m.z()};
}

void addCheckerboard(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                     const Eigen::Isometry3d& T, const CheckerboardSpec& spec, nlohmann::json& out) {
  const CheckerboardEvaluation e = evaluateCheckerboard(cloud, image, camera, T, spec);
  spdlog::info("checkerboard:      {} corners in the image; board in the cloud from {} points, {:.3f} x {:.3f} m, "
               "{:.1f} m away",
               e.image_corners.size(), e.board.points, e.board.size.x(), e.board.size.y(), e.board.centre.norm());
  spdlog::info("NRE:               {:.2f} px (mean {:.2f} px, worst {:.2f} px)", e.reprojection.nre_px,
               e.reprojection.mean_px, e.reprojection.max_px);
  spdlog::debug("board plane RMS {:.1f} mm, outline RMS {:.1f} mm, centre [{:.3f} {:.3f} {:.3f}] m (LiDAR frame)",
                1000 * e.board.plane_rms, 1000 * e.board.outline_rms, e.board.centre.x(), e.board.centre.y(),
                e.board.centre.z());
  out["nre_px"] = e.reprojection.nre_px;
  out["mean_reprojection_px"] = e.reprojection.mean_px;
  out["max_reprojection_px"] = e.reprojection.max_px;
  out["board"] = {{"points", e.board.points},
                  {"size_m", {e.board.size.x(), e.board.size.y()}},
                  {"centre_lidar_m", {e.board.centre.x(), e.board.centre.y(), e.board.centre.z()}},
                  {"plane_rms_m", e.board.plane_rms},
                  {"outline_rms_m", e.board.outline_rms}};
}

void addTargetless(const TargetlessScorer& scorer, const Eigen::Isometry3d& T, const std::string& label,
                   nlohmann::json& out) {
  const TargetlessScore s = scorer.score(T);
  std::string mi = s.mutual_information_bits ? fmt::format("{:.4f} bits", *s.mutual_information_bits) : "n/a";
  spdlog::info("targetless{}: edge alignment {:.4f} ({} edge points in view), mutual information {}", label,
               s.edge_alignment, s.edge_points_visible, mi);
  out["edge_alignment"] = s.edge_alignment;
  out["edge_points_visible"] = s.edge_points_visible;
  if (s.mutual_information_bits) out["mutual_information_bits"] = *s.mutual_information_bits;
}

void run(const EvaluateArgs& args) {
  const Eigen::Isometry3d T = readExtrinsic(args.extrinsic);
  spdlog::debug("extrinsic {}: t = [{:.4f} {:.4f} {:.4f}] m", args.extrinsic, T.translation().x(), T.translation().y(),
                T.translation().z());
  const bool have_pair = !args.clouds.empty() && !args.image.empty() && !args.camera.empty();
  if (!have_pair && (!args.clouds.empty() || !args.image.empty() || !args.camera.empty()))
    throw InputError("--cloud/--image/--camera", "give all three to measure on the data");
  if (!have_pair && !args.checkerboard.empty())
    throw InputError("--checkerboard", "needs --cloud, --image and --camera");
  if (!have_pair && args.ground_truth.empty())
    throw InputError("--extrinsic", "nothing to measure it against: give --ground-truth and/or --cloud, --image "
                                    "and --camera");
  nlohmann::json out;
  std::optional<Eigen::Isometry3d> truth;
  if (!args.ground_truth.empty()) {
    truth = readExtrinsic(args.ground_truth);
    addPoseError(T, *truth, out);
  }
  if (have_pair) {
    PointCloud cloud;
    for (const auto& path : args.clouds) cloud.append(readPointCloud(path));
    const ImageU8 image = readImage(args.image);
    const auto camera = readCamera(args.camera, ImageSize{image.width, image.height});
    checkImageMatchesCamera(args.image, {image.width, image.height}, *camera);
    if (!args.checkerboard.empty()) {
      CheckerboardSpec spec = parseCheckerboardSpec(args.checkerboard);
      if (!args.board_size.empty()) spec.board_size_m = parseBoardSize(args.board_size);
      // Under a wrong extrinsic the board may not be found at all: that is a finding about the extrinsic,
      // reported beside the errors that could still be measured, not a reason to measure nothing.
      try {
        addCheckerboard(cloud, image, *camera, T, spec, out);
      } catch (const InputError& e) {
        spdlog::warn("checkerboard: NRE not measured: {}", e.what());
        out["nre_error"] = e.what();
      }
    }
    const TargetlessScorer scorer(cloud, image, *camera);
    addTargetless(scorer, T, "", out);
    if (truth) {
      nlohmann::json of_truth;
      addTargetless(scorer, *truth, " (ground truth)", of_truth);
      out["ground_truth_scores"] = of_truth;
    }
  }
  if (!args.json.empty()) {
    std::ofstream file(args.json);
    if (!(file << out.dump(2) << "\n")) throw InputError(args.json, "cannot write");
  }
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  auto* cmd = app.add_subcommand("evaluate", "Measure an extrinsic: errors against a ground truth, the checkerboard "
                                             "reprojection error (NRE), targetless alignment scores");
  cmd->add_option("--extrinsic", args->extrinsic, "The extrinsic to evaluate (calibration.json or any extrinsic file)")
      ->required();
  cmd->add_option("--ground-truth", args->ground_truth, "The true T_camera_lidar (any extrinsic file)");
  cmd->add_option("--cloud", args->clouds, "Point cloud(s) of the pair (repeat to merge scans of a static rig)");
  cmd->add_option("--image", args->image, "Camera image of the pair")->check(CLI::ExistingFile);
  cmd->add_option("--camera", args->camera, "Camera intrinsics (any camera file calibrate reads)");
  cmd->add_option("--checkerboard", args->checkerboard,
                  "Board in view: COLSxROWS:SQUARE_M, inner corners and square size, e.g. 8x6:0.07");
  cmd->add_option("--board-size", args->board_size,
                  "Outer board size WIDTHxHEIGHT in metres (pattern centred on it); default: fitted to the points");
  cmd->add_option("--json", args->json, "Also write the measures to this JSON file");
  cmd->callback([args] { run(*args); });
}

}  // namespace raves::cli
