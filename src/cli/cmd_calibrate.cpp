#include <spdlog/spdlog.h>
#include <tbb/global_control.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "progress.hpp"
#include "raves/calib/calibrate.hpp"
#include "raves/core/error.hpp"
#include "raves/io/calibration_io.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "raves/render/colourise.hpp"
#include "raves/render/overlay.hpp"
#include "raves/report/heat_map.hpp"
#include "raves/report/html_report.hpp"
#include "raves/report/summary.hpp"

namespace raves::cli {

namespace {

struct CalibrateArgs {
  std::vector<std::string> clouds;
  std::string image, camera, out, initial, bin_fields;
  bool no_distribution_weights = false;
  int threads = 0;
  double min_range = 0.5, max_range = 120.0;
};

PointCloud loadMerged(const std::vector<std::string>& paths, const CloudReadOptions& read) {
  PointCloud merged;
  for (const auto& path : paths) {
    CloudReadReport report;
    PointCloud cloud = readPointCloud(path, read, &report);
    if (report.dropped_non_finite > 0)
      spdlog::info("{}: dropped {} non-finite points", path, report.dropped_non_finite);
    merged.append(cloud);
  }
  return merged;
}

// What the calibration was run on, for the report.
void writeInputs(const std::filesystem::path& path, const CalibrateArgs& args) {
  nlohmann::json j{{"clouds", args.clouds}, {"image", args.image}, {"camera", args.camera}};
  if (!args.initial.empty()) j["initial"] = args.initial;
  j["distribution_weights"] = !args.no_distribution_weights;
  j["min_range_m"] = args.min_range;
  j["max_range_m"] = args.max_range;
  std::ofstream out(path);
  if (!(out << j.dump(2) << "\n")) throw InputError(path.string(), "cannot write");
}

void run(const CalibrateArgs& args) {
  std::optional<tbb::global_control> threads;
  if (args.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, args.threads);

  CloudReadOptions read;
  if (!args.bin_fields.empty()) read.bin_fields = parseBinFields(args.bin_fields);
  const PointCloud cloud = loadMerged(args.clouds, read);
  const ImageU8 image = readImage(args.image);
  const auto camera = readCamera(args.camera, ImageSize{image.width, image.height});
  checkImageMatchesCamera(args.image, {image.width, image.height}, *camera);

  CalibrationOptions options;
  options.distribution_weights = !args.no_distribution_weights;
  options.min_range_m = args.min_range;
  options.max_range_m = args.max_range;
  if (!args.initial.empty()) options.initial = readExtrinsic(args.initial);
  Progress progress;
  options.progress = [&](const std::string& stage, double fraction) { progress.update(stage, fraction); };

  CalibrationDiagnostics diagnostics;
  const CalibrationResult result = calibrate(cloud, image, *camera, options, &diagnostics);
  progress.finish();

  const std::filesystem::path out = args.out;
  std::filesystem::create_directories(out);
  writeCalibrationJson(out / "calibration.json", result);
  writeCalibrationYaml(out / "calibration.yaml", result);
  writeInputs(out / kInputsFileName, args);
  writeImage(out / "overlay_initial.png", drawOverlay(image, cloud, *camera, diagnostics.T_initial));
  writeImage(out / "overlay_refined.png", drawOverlay(image, cloud, *camera, result.T_camera_lidar));
  std::vector<double> totals;
  for (const auto& c : diagnostics.contributions) totals.push_back(c.sum());
  writeImage(out / "contribution_heatmap.png", contributionHeatMap(image, diagnostics.feature_pixels, totals));
  const auto colours = colourisePoints(cloud, image, *camera, result.T_camera_lidar);
  writePly(out / "colourised.ply", cloud, &colours.rgb);

  spdlog::info("{}", calibrationSummary(result));
  spdlog::info("results written to {}", out.string());
  if (!result.ok) throw std::runtime_error("calibration failed: " + result.failure_reason);
}

}  // namespace

void addCalibrateCommand(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  auto* cmd = app.add_subcommand("calibrate", "Find T_camera_lidar from a point cloud and an image, with no target "
                                              "and no initial guess");
  cmd->add_option("--cloud", args->clouds,
                  "Point cloud file (.pcd, .ply, KITTI .bin); repeat for several scans of a static rig, which are "
                  "merged")
      ->required();
  cmd->add_option("--image", args->image, "Camera image (any format OpenCV reads)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--camera", args->camera,
                  "Camera intrinsics: ROS camera_info YAML, OpenCV YAML, JSON or KITTI calibration text")
      ->required();
  cmd->add_option("--out", args->out, "Output directory for calibration.json/.yaml, overlays, heat map, coloured cloud")
      ->required();
  cmd->add_option("--initial", args->initial,
                  "Optional rough guess of T_camera_lidar (any extrinsic file); trusted only to about 20 degrees");
  cmd->add_flag("--no-distribution-weights", args->no_distribution_weights,
                "Weigh every feature equally (turns off the feature-distribution weighting; for ablation)");
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--bin-fields", args->bin_fields,
                  "Field layout of raw float32 .bin clouds, e.g. x,y,z,intensity,ring ('_' skips a float); default "
                  "KITTI's x,y,z,intensity");
  cmd->add_option("--min-range", args->min_range, "Ignore points nearer than this (m)")->capture_default_str();
  cmd->add_option("--max-range", args->max_range, "Ignore points farther than this (m)")->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace raves::cli
