#include <spdlog/spdlog.h>
#include <tbb/global_control.h>
#include <tbb/parallel_invoke.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <memory>
#include <optional>

#include "calibrate_bag_input.hpp"
#include "cloud_inputs.hpp"
#include "commands.hpp"
#include "dense_cloud.hpp"
#include "matcher_choice.hpp"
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
  std::vector<std::string> clouds, pairs;
  std::string image, camera, out, initial, bin_fields;
  std::string matcher = "akaze", xfeat_model;
  bool no_distribution_weights = false, local_map = false;
  int threads = 0, image_sweep = -1, max_working_width = CalibrationOptions{}.max_working_width_px;
  double min_range = 0.5, max_range = 120.0;
  std::vector<double> lidar_position;
  std::vector<double> initial_trust{CalibrationOptions{}.initial_radius_deg, CalibrationOptions{}.initial_trust_m};
  BagInputOptions bag;
};

// One view of the rig: the cloud and the image taken with it.
struct View {
  PointCloud cloud;
  ImageU8 image;
  /// Where a spinning LiDAR sits in the frame of merged clouds, when their first one shows it away from the
  /// origin: the merged cloud no longer shows it (sensor_origin.hpp).
  std::optional<Eigen::Vector3d> lidar_position;
};

// Several clouds: the scans of a static rig (accumulated) or, with --local-map, the sweeps of a moving one.
View loadEvidence(const std::vector<std::string>& cloud_arguments, const CalibrateArgs& args,
                  const CloudReadOptions& read) {
  std::vector<PointCloud> clouds = readClouds(expandCloudArguments(cloud_arguments), read);
  View view;
  view.lidar_position = lidarAwayFromOrigin(clouds);
  const Eigen::Vector3d at = view.lidar_position.value_or(Eigen::Vector3d::Zero());
  if (!args.local_map) {
    view.cloud = accumulateScans(std::move(clouds), at);
  } else {
    mapping::LocalMapOptions options;
    if (args.image_sweep >= 0) options.reference_sweep = args.image_sweep;
    view.cloud = buildMap(std::move(clouds), options, at).cloud;
  }
  return view;
}

// A --pair argument, CLOUD,IMAGE: split at the last comma (the cloud may be a glob or directory).
std::pair<std::string, std::string> splitPair(const std::string& argument) {
  const std::size_t comma = argument.rfind(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 == argument.size())
    throw InputError(argument, "a --pair is CLOUD,IMAGE (a point cloud and the image taken with it)");
  return {argument.substr(0, comma), argument.substr(comma + 1)};
}

// The image, and the camera read for the first image's size; every image must match the camera.
ImageU8 loadImage(const std::string& path, const CalibrateArgs& args, std::unique_ptr<CameraModel>& camera) {
  ImageU8 image = readImage(path);
  if (!camera) camera = readCamera(args.camera, ImageSize{image.width, image.height});
  checkImageMatchesCamera(path, {image.width, image.height}, *camera);
  return image;
}

// What the calibration was run on, for the report.
void writeInputs(const std::filesystem::path& path, const CalibrateArgs& args) {
  nlohmann::json j{{"clouds", args.clouds}, {"image", args.image}, {"camera", args.camera}};
  if (!args.pairs.empty()) j["pairs"] = args.pairs;
  if (!args.initial.empty()) {
    j["initial"] = args.initial;
    j["initial_trust_deg_m"] = args.initial_trust;
  }
  if (!args.lidar_position.empty()) j["lidar_position_m"] = args.lidar_position;
  j["distribution_weights"] = !args.no_distribution_weights;
  j["matcher"] = args.matcher;
  j["min_range_m"] = args.min_range;
  j["max_range_m"] = args.max_range;
  j["max_working_width_px"] = args.max_working_width;
  std::ofstream out(path);
  if (!(out << j.dump(2) << "\n")) throw InputError(path.string(), "cannot write");
}

// Overlays, heat map and coloured cloud of view `index`: the first under the plain names, the others with
// "_pair<N>" (N counting from 1) before the extension.
void writeViewOutputs(const std::filesystem::path& out, std::size_t index, const View& view, const CameraModel& camera,
                      const CalibrationResult& result, const CalibrationDiagnostics& diagnostics) {
  const std::string suffix = index == 0 ? "" : "_pair" + std::to_string(index + 1);
  auto overlay = [&](const char* name, const Eigen::Isometry3d& T) {
    writeImage(out / (name + suffix + ".png"), drawOverlay(view.image, view.cloud, camera, T));
  };
  auto heatMap = [&] {
    std::vector<Eigen::Vector2d> pixels;
    std::vector<double> totals;
    for (std::size_t i = 0; i < diagnostics.contributions.size(); ++i)
      if (diagnostics.feature_pairs[i] == int(index)) {
        pixels.push_back(diagnostics.feature_pixels[i]);
        totals.push_back(diagnostics.contributions[i].sum());
      }
    writeImage(out / ("contribution_heatmap" + suffix + ".png"), contributionHeatMap(view.image, pixels, totals));
  };
  auto colouredCloud = [&] {
    const auto colours = colourisePoints(view.cloud, view.image, camera, result.T_camera_lidar);
    writePly(out / ("colourised" + suffix + ".ply"), view.cloud, &colours.rgb);
  };
  // Independent files: encoding a 24-megapixel PNG takes about a second, so they are written side by side.
  tbb::parallel_invoke([&] { overlay("overlay_initial", diagnostics.T_initial); },
                       [&] { overlay("overlay_refined", result.T_camera_lidar); }, heatMap, colouredCloud);
}

void run(const CalibrateArgs& args) {
  std::optional<tbb::global_control> threads;
  if (args.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, args.threads);
  const std::shared_ptr<const Matcher> matcher = matcherByName(args.matcher, args.xfeat_model);
  if (!(args.initial_trust[0] > 0.0 && args.initial_trust[0] <= 180.0 && args.initial_trust[1] > 0.0))
    throw InputError("--initial-trust", "expected DEG,M with 0 < DEG <= 180 and M > 0");

  std::vector<View> views;
  std::unique_ptr<CameraModel> camera;
  if (!args.bag.bag.empty()) {
    BagInputOptions bag = args.bag;
    bag.camera_file = args.camera;
    CalibrationInputs inputs = loadBagInputs(bag);
    views.push_back({std::move(inputs.cloud), std::move(inputs.image), inputs.lidar_position});
    camera = std::move(inputs.camera);
  } else {
    if ((args.pairs.empty() && (args.clouds.empty() || args.image.empty())) || args.camera.empty())
      throw InputError("calibrate", "give --cloud, --image and --camera, or --bag, or --pair and --camera");
    CloudReadOptions read;
    if (!args.bin_fields.empty()) read.bin_fields = parseBinFields(args.bin_fields);
    if (args.pairs.empty()) {
      views.push_back(loadEvidence(args.clouds, args, read));
      views.back().image = loadImage(args.image, args, camera);
    } else {
      for (const std::string& pair : args.pairs) {
        const auto [cloud, image] = splitPair(pair);
        views.push_back(loadEvidence({cloud}, args, read));
        views.back().image = loadImage(image, args, camera);
      }
    }
  }

  CalibrationOptions options;
  options.distribution_weights = !args.no_distribution_weights;
  options.min_range_m = args.min_range;
  options.max_range_m = args.max_range;
  options.max_working_width_px = args.max_working_width;
  options.matcher = matcher;
  if (!args.initial.empty()) options.initial = readExtrinsic(args.initial);
  options.initial_radius_deg = args.initial_trust[0];
  options.initial_trust_m = args.initial_trust[1];
  if (!args.lidar_position.empty())
    options.lidar_position = Eigen::Vector3d(args.lidar_position[0], args.lidar_position[1], args.lidar_position[2]);
  for (const View& view : views)
    if (!options.lidar_position && view.lidar_position) options.lidar_position = view.lidar_position;
  Progress progress;
  options.progress = [&](const std::string& stage, double fraction) { progress.update(stage, fraction); };

  std::vector<CalibrationPair> pairs;
  for (const View& view : views) pairs.push_back({&view.cloud, &view.image});
  CalibrationDiagnostics diagnostics;
  const CalibrationResult result = calibrate(pairs, *camera, options, &diagnostics);
  progress.finish();

  const std::filesystem::path out = args.out;
  std::filesystem::create_directories(out);
  writeCalibrationJson(out / "calibration.json", result);
  writeCalibrationYaml(out / "calibration.yaml", result);
  writeInputs(out / kInputsFileName, args);
  for (std::size_t i = 0; i < views.size(); ++i) writeViewOutputs(out, i, views[i], *camera, result, diagnostics);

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
                  "Point cloud file (.pcd, .ply, KITTI .bin), directory or glob; repeat for several scans of a static "
                  "rig, which are merged without what moved between them");
  auto* local_map = cmd->add_flag("--local-map", args->local_map,
                                  "The clouds (of each --pair) are consecutive sweeps of a moving rig: deskew, "
                                  "register and merge them into a local map first");
  cmd->add_option("--image-sweep", args->image_sweep,
                  "With --local-map: the sweep taken with the image, counting from 0 (default: count / 2)")
      ->check(CLI::NonNegativeNumber)
      ->needs(local_map);
  cmd->add_option("--image", args->image, "Camera image (any format OpenCV reads)")->check(CLI::ExistingFile);
  auto* pair = cmd->add_option(
      "--pair", args->pairs,
      "CLOUD,IMAGE: one view of the rig (CLOUD a file, directory or glob as for --cloud); repeat for several views "
      "of one rig (other scenes or frames of a drive: one camera, one extrinsic), calibrated together instead of "
      "--cloud and --image. The first pair's overlays, heat map and coloured cloud have the usual names, pair N's "
      "end in _pairN (overlay_refined_pair2.png, ...); statistics give each pair's alignment");
  pair->excludes(cmd->get_option("--cloud"))->excludes(cmd->get_option("--image"));
  cmd->add_option("--camera", args->camera,
                  "Camera intrinsics: ROS camera_info YAML, OpenCV YAML, JSON or KITTI calibration text (with --bag: "
                  "instead of a camera_info topic)");
  auto* bag = cmd->add_option("--bag", args->bag.bag,
                              "Recording (ROS 1 .bag, ROS 2 bag directory or .db3, .mcap) to take the cloud, image and "
                              "camera_info from, instead of --cloud and --image");
  bag->excludes(cmd->get_option("--cloud"))->excludes(cmd->get_option("--image"))->excludes(pair);
  cmd->add_option("--lidar-topic", args->bag.lidar_topic, "With --bag: point cloud topic (default: the only one)")->needs(bag);
  cmd->add_option("--image-topic", args->bag.image_topic, "With --bag: image topic (default: the only one)")->needs(bag);
  cmd->add_option("--camera-info-topic", args->bag.camera_info_topic,
                  "With --bag: camera_info topic (default: the only one)")->needs(bag);
  cmd->add_option("--start", args->bag.start, "With --bag: seconds after the recording's first message")->needs(bag);
  cmd->add_option("--duration", args->bag.duration,
                  "With --bag: use the clouds of this many seconds from --start, accumulated when the rig stood still, "
                  "else built into a local map (default: one cloud)")->needs(bag);
  cmd->add_option("--out", args->out, "Output directory for calibration.json/.yaml, overlays, heat map, coloured cloud")
      ->required();
  cmd->add_option("--initial", args->initial,
                  "Optional rough guess of T_camera_lidar (any extrinsic file); trusted only as far as --initial-trust");
  cmd->add_option("--initial-trust", args->initial_trust,
                  "DEG,M: how far --initial may be off, in degrees of rotation and metres of camera centre; the "
                  "search looks that far around it and an answer beyond is a failure. Closer than the default suits "
                  "a calibration re-checked after a small change, e.g. 3,0.2")
      ->expected(2)
      ->delimiter(',')
      ->capture_default_str()
      ->needs("--initial");
  cmd->add_flag("--no-distribution-weights", args->no_distribution_weights,
                "Weigh every feature equally (turns off the feature-distribution weighting; for ablation)");
  cmd->add_option("--matcher", args->matcher,
                  std::string("Feature matcher of the matching route, whose candidates join the search's on dense "
                              "clouds: ") + kMatcherNames)
      ->capture_default_str();
  cmd->add_option("--xfeat-model", args->xfeat_model, "XFeat network (.onnx) for --matcher xfeat")
      ->check(CLI::ExistingFile);
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--bin-fields", args->bin_fields,
                  "Field layout of raw float32 .bin clouds, e.g. x,y,z,intensity,ring ('_' skips a float); default "
                  "KITTI's x,y,z,intensity");
  cmd->add_option("--lidar-position", args->lidar_position,
                  "X,Y,Z: where the LiDAR sits in the clouds' frame (m), for clouds stored in a vehicle's frame; the "
                  "search looks from there and the result stays in the clouds' frame. Default: found from a spinning "
                  "LiDAR's rings when they show it away from the origin (0,0,0 turns that off)")
      ->expected(3)
      ->delimiter(',');
  cmd->add_option("--min-range", args->min_range, "Ignore points nearer than this (m)")->capture_default_str();
  cmd->add_option("--max-range", args->max_range, "Ignore points farther than this (m)")->capture_default_str();
  cmd->add_option("--max-working-width", args->max_working_width,
                  "Wider images are calibrated downscaled to this many pixels (the result and the outputs are for "
                  "the full image); finer pixels than the LiDAR resolves only cost time")
      ->capture_default_str()
      ->check(CLI::Range(320, 100000));
  cmd->callback([args] { run(*args); });
}

}  // namespace raves::cli
