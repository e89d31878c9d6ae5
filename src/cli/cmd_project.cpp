#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "raves/core/error.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "raves/render/colourise.hpp"
#include "raves/render/lidar_image.hpp"
#include "raves/render/overlay.hpp"

namespace raves::cli {

namespace {

struct ProjectArgs {
  std::string cloud, image, camera, extrinsic, out, bin_fields, colour = "depth";
  int dot_radius = 1, splat_radius = 2;
  double min_range = 0.5, max_range = 200.0;
};

ImageU8 toGrey8(const ImageF& intensity) {
  ImageU8 grey(intensity.width, intensity.height, 1);
  for (std::size_t i = 0; i < grey.data.size(); ++i)
    grey.data[i] = std::uint8_t(std::lround(std::clamp(intensity.data[i], 0.0f, 1.0f) * 255.0f));
  return grey;
}

void run(const ProjectArgs& args) {
  CloudReadOptions read;
  if (!args.bin_fields.empty()) read.bin_fields = parseBinFields(args.bin_fields);
  CloudReadReport report;
  const PointCloud cloud = readPointCloud(args.cloud, read, &report);
  if (report.dropped_non_finite > 0) spdlog::info("{}: dropped {} non-finite points", args.cloud, report.dropped_non_finite);
  const ImageU8 image = readImage(args.image);
  const auto camera = readCamera(args.camera, ImageSize{image.width, image.height});
  checkImageMatchesCamera(args.image, {image.width, image.height}, *camera);
  const Eigen::Isometry3d T_camera_lidar = readExtrinsic(args.extrinsic);
  if (args.colour == "intensity" && !cloud.hasIntensity())
    spdlog::warn("{}: the cloud has no intensity; colouring by depth", args.cloud);

  const std::filesystem::path out = args.out;
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) throw InputError(args.out, "cannot create the output directory: " + error.message());

  OverlayOptions overlay;
  overlay.colour = args.colour == "intensity" ? OverlayColour::Intensity : OverlayColour::Depth;
  overlay.dot_radius = args.dot_radius;
  overlay.min_depth = args.min_range;
  overlay.max_depth = args.max_range;
  writeImage(out / "overlay.png", drawOverlay(image, cloud, *camera, T_camera_lidar, overlay));

  LidarImageOptions render;
  render.splat_radius = args.splat_radius;
  render.min_depth = args.min_range;
  render.max_depth = args.max_range;
  const LidarImage lidar = renderLidarImage(cloud, *camera, T_camera_lidar, render);
  writeImage(out / "lidar_intensity.png", toGrey8(lidar.intensity));

  const PointColours colours = colourisePoints(cloud, image, *camera, T_camera_lidar);
  writePly(out / "colourised.ply", cloud, &colours.rgb);

  spdlog::info("{} points ({}), {} seen by the camera and coloured; written to {}", cloud.size(), report.format,
               colours.visible_count, out.string());
}

}  // namespace

void addProjectCommand(CLI::App& app) {
  auto args = std::make_shared<ProjectArgs>();
  auto* cmd = app.add_subcommand(
      "project", "Draw a point cloud on its camera image with a given extrinsic, and colour the cloud from the image");
  cmd->footer("Writes OUT/overlay.png (points on the image), OUT/lidar_intensity.png (the LiDAR intensity image seen "
              "through the camera) and OUT/colourised.ply (points the camera sees take its colour; the rest are grey).");
  cmd->add_option("--cloud", args->cloud, "Point cloud file (.pcd, .ply, KITTI or raw float32 .bin)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--image", args->image, "Camera image (any format OpenCV reads)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--camera", args->camera,
                  "Camera intrinsics: ROS camera_info YAML, OpenCV YAML, JSON or KITTI calibration text")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--extrinsic", args->extrinsic,
                  "T_camera_lidar: calibration.json/.yaml, {\"T_camera_lidar\": 4x4} JSON, translation + quaternion "
                  "JSON/YAML, KITTI calibration text or OpenCalib calib.txt")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Output directory (created if missing)")->required();
  cmd->add_option("--bin-fields", args->bin_fields,
                  "Field layout of raw float32 .bin clouds, e.g. x,y,z,intensity,ring ('_' skips a float); default "
                  "KITTI's x,y,z,intensity");
  cmd->add_option("--colour", args->colour, "Colour the overlay's points by depth (near red, far blue) or intensity")
      ->capture_default_str()
      ->check(CLI::IsMember({"depth", "intensity"}));
  cmd->add_option("--dot-radius", args->dot_radius, "Radius of the overlay's dots in pixels (0: one pixel)")
      ->capture_default_str()
      ->check(CLI::Range(0, 20));
  cmd->add_option("--splat-radius", args->splat_radius,
                  "Radius in pixels each point covers in lidar_intensity.png (larger fills sparse scans)")
      ->capture_default_str()
      ->check(CLI::Range(0, 20));
  cmd->add_option("--min-range", args->min_range, "Ignore points nearer than this (m)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-range", args->max_range, "Ignore points farther than this (m)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->callback([args] { run(*args); });
}

}  // namespace raves::cli
