// raves-calib map: the dense cloud of several scans on its own, for a look before calibrating or for other
// tools: a local map of a moving rig's sweeps with its trajectory, or a static rig's accumulated scans.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>

#include "cloud_inputs.hpp"
#include "commands.hpp"
#include "dense_cloud.hpp"
#include "raves/core/error.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "raves/mapping/trajectory_io.hpp"

namespace raves::cli {
namespace {

struct MapArgs {
  std::vector<std::string> clouds;
  std::string out, bin_fields;
  int image_sweep = -1;
  bool static_rig = false, no_deskew = false, sway = false;
  double sweep_period = 0.1;
};

void writeCloud(const std::filesystem::path& path, const PointCloud& cloud) {
  if (path.extension() == ".ply")
    writePly(path, cloud);
  else if (path.extension() == ".pcd")
    writePcd(path, cloud, PcdEncoding::BinaryCompressed);
  else
    throw InputError(path.string(), "the map is written as .pcd or .ply");
}

void run(const MapArgs& args) {
  CloudReadOptions read;
  if (!args.bin_fields.empty()) read.bin_fields = parseBinFields(args.bin_fields);
  const std::filesystem::path out = args.out;
  if (out.extension() != ".pcd" && out.extension() != ".ply") throw InputError(args.out, "the map is written as .pcd or .ply");
  std::vector<PointCloud> clouds = readClouds(expandCloudArguments(args.clouds), read);
  const Eigen::Vector3d lidar_position = lidarAwayFromOrigin(clouds).value_or(Eigen::Vector3d::Zero());
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  if (args.static_rig) {
    writeCloud(out, accumulateScans(std::move(clouds), lidar_position));
    spdlog::info("map written to {}", out.string());
    return;
  }
  mapping::LocalMapOptions options;
  if (args.image_sweep >= 0) options.reference_sweep = args.image_sweep;
  options.deskew = !args.no_deskew;
  options.sway = args.sway;
  options.timing.period_s = args.sweep_period;
  const mapping::LocalMap map = buildMap(std::move(clouds), options, lidar_position);
  writeCloud(out, map.cloud);
  std::filesystem::path json = out, tum = out;
  json.replace_extension().concat("_trajectory.json");
  tum.replace_extension().concat("_trajectory.tum");
  mapping::writeTrajectoryJson(json, map);
  mapping::writeTrajectoryTum(tum, map);
  spdlog::info("map written to {}, trajectory to {} and {}", out.string(), json.string(), tum.string());
}

}  // namespace

void addMapCommand(CLI::App& app) {
  auto args = std::make_shared<MapArgs>();
  auto* cmd = app.add_subcommand("map", "Merge several scans into one dense cloud: a local map of a moving rig's "
                                        "sweeps (with its trajectory), or a static rig's scans; moving objects removed");
  cmd->footer("Besides the map, writes <out>_trajectory.json (start, mid-sweep and end poses of every sweep, fit, "
              "removed points) and <out>_trajectory.tum (time tx ty tz qx qy qz qw), poses in the map frame: the "
              "LiDAR at the middle of the image sweep.");
  cmd->add_option("--cloud", args->clouds,
                  "Sweep or scan: a file (.pcd, .ply, .bin), a directory of them or a glob pattern, in time order; repeat")
      ->required();
  cmd->add_option("--out", args->out, "The map, .pcd or .ply")->required();
  cmd->add_option("--image-sweep", args->image_sweep,
                  "Sweep whose frame (at mid-sweep) the map is in, counting from 0 (default: the middle one, count / 2)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--static", args->static_rig, "The scans come from a rig that did not move: accumulate, do not register");
  cmd->add_flag("--no-deskew", args->no_deskew, "Take the sweeps as already motion-compensated");
  cmd->add_flag("--sway", args->sway,
                "A hand-held rig: merge each sweep deskewed under constant acceleration, through the poses of the sweeps "
                "before and after it, not constant velocity (the sweeps' start and end poses follow a walk's sway better)")
      ->excludes("--no-deskew")
      ->excludes("--static");
  cmd->add_option("--sweep-period", args->sweep_period,
                  "Seconds per sweep (one revolution), for the per-point times and the velocity between sweeps")
      ->check(CLI::Range(0.001, 10.0))
      ->capture_default_str();
  cmd->add_option("--bin-fields", args->bin_fields, "Field layout of raw float32 .bin clouds, as for calibrate");
  cmd->callback([args] { run(*args); });
}

}  // namespace raves::cli
