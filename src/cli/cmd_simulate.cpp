// raves-calib simulate: a synthetic LiDAR + camera case with exact ground truth.
#include <spdlog/spdlog.h>

#include <memory>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "raves/core/opencv_bridge.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/render/lidar_image.hpp"
#include "raves/sim/case_writer.hpp"
#include "raves/sim/simulation.hpp"

namespace raves::cli {
namespace {

struct SimulateArgs {
  std::string scene = "outdoor", checkerboard_base = "indoor", lidar = "livox-avia", camera = "pinhole";
  std::string motion = "static", out, extrinsic, preview;
  std::uint64_t seed = 0;
  bool random_extrinsic = false, checkerboard = false, noise_free = false, min_overlap_given = false;
  double min_overlap = 0.5, integration = 0.1, image_scale = 1.0;
  int frames = 1, movers = 0, image_frame = -1, width = 0;
  std::vector<double> azimuth_window;
};

// The image beside the LiDAR intensity image seen through the same camera with the ground truth (the image
// sweep's cloud), both kPreviewWidth wide: for judging the simulation by eye.
ImageU8 preview(const sim::SimulatedCase& c) {
  constexpr int kPreviewWidth = 400;
  const auto camera = c.camera->scaled(double(kPreviewWidth) / c.camera->width());
  LidarImageOptions options;
  options.splat_radius = 1;
  const LidarImage lidar = renderLidarImage(c.clouds[std::size_t(c.image_frame)], *camera, c.T_camera_lidar, options);
  cv::Mat image, intensity;
  cv::resize(asMat(c.image), image, cv::Size(camera->width(), camera->height()), 0, 0, cv::INTER_AREA);
  asMat(lidar.intensity).convertTo(intensity, CV_8U, 255.0);
  cv::cvtColor(intensity, intensity, cv::COLOR_GRAY2BGR);
  cv::Mat side_by_side;
  cv::hconcat(image, intensity, side_by_side);
  return fromMat<std::uint8_t>(side_by_side);
}

void run(const SimulateArgs& a) {
  sim::SimulationOptions o;
  if (a.scene == "checkerboard") {
    o.scene = sim::parseSceneKind(a.checkerboard_base);
    o.checkerboard = true;
  } else {
    o.scene = sim::parseSceneKind(a.scene);
    o.checkerboard = a.checkerboard;
  }
  o.lidar = sim::parseLidarKind(a.lidar);
  o.camera = sim::parseCameraKind(a.camera);
  o.motion = sim::parseMotionKind(a.motion);
  o.seed = a.seed;
  if (!a.extrinsic.empty()) o.extrinsic = readExtrinsic(a.extrinsic);
  o.random_extrinsic = a.random_extrinsic;
  o.min_overlap = a.min_overlap;
  o.lower_unreachable_overlap = !a.min_overlap_given;
  o.frames = a.frames;
  if (a.image_frame >= 0) o.image_frame = a.image_frame;
  o.movers = a.movers;
  o.integration_s = a.integration;
  if (!a.azimuth_window.empty()) o.azimuth_window_deg = {a.azimuth_window[0], a.azimuth_window[1]};
  o.image_scale = a.image_scale;
  if (a.width > 0) o.image_width = a.width;
  if (a.noise_free) o.noiseFree();

  const sim::SimulatedCase c = sim::simulate(o);
  if (o.random_extrinsic && c.overlap < o.min_overlap)
    spdlog::warn("no mounting of this camera and LiDAR reaches an overlap of {:.2f}; this one's is {:.2f}", o.min_overlap,
                 c.overlap);
  sim::writeSimulatedCase(c, a.out);
  if (!a.preview.empty()) writeImage(a.preview, preview(c));
  std::size_t points = 0;
  for (const auto& cloud : c.clouds) points += cloud.size();
  spdlog::info("simulated {} {} + {} + {}: {} frame(s), {} points, {}x{} image, overlap {:.2f} -> {}", sim::sceneKindName(o.scene),
               o.checkerboard ? "with checkerboard" : "", sim::lidarKindName(o.lidar), sim::cameraKindName(o.camera),
               c.clouds.size(), points, c.image.width, c.image.height, c.overlap, a.out);
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand("simulate", "Generate a synthetic LiDAR + camera case with exact ground truth");
  cmd->footer(
      "Writes cloud.pcd (cloud_000.pcd, ... for sequences), image.png, camera.yaml, ground_truth.json "
      "({\"T_camera_lidar\": 4x4 row-major}) and manifest.json to --out. The same options and seed give the same bytes.");
  cmd->add_option("--scene", args->scene, "indoor, outdoor, semi-structured or checkerboard (--checkerboard-base plus a board)")
      ->capture_default_str();
  cmd->add_option("--checkerboard-base", args->checkerboard_base, "Scene under --scene checkerboard")->capture_default_str();
  cmd->add_flag("--checkerboard", args->checkerboard, "Add a calibration board in view to any scene");
  cmd->add_option("--lidar", args->lidar, "livox-avia, vlp16, hdl64 or os1-128")->capture_default_str();
  cmd->add_option("--camera", args->camera, "pinhole (1280x720), fullframe (6000x4000) or fisheye (1280x1024, 190 deg)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Random seed: scene layout, mounting, noise")->capture_default_str();
  cmd->add_option("--out", args->out, "Output directory (created)")->required();
  auto* extrinsic = cmd->add_option("--extrinsic", args->extrinsic,
                                    "T_camera_lidar from a file (e.g. {\"T_camera_lidar\": 4x4 row-major}); default: "
                                    "camera looking along LiDAR x, a few cm away");
  cmd->add_flag("--random-extrinsic", args->random_extrinsic,
                "Any rotation in SO(3) and a translation up to 0.5 m, redrawn until the overlap reaches --min-overlap")
      ->excludes(extrinsic);
  auto* min_overlap =
      cmd->add_option("--min-overlap", args->min_overlap,
                      "Least fraction of imaged pixels whose direction the LiDAR's field of view covers (random "
                      "mountings). Not given, where no mounting reaches 0.5 (a fisheye beside a LiDAR of narrower "
                      "view), 80 % of the best of 20000 draws")
          ->check(CLI::Range(0.0, 1.0))
          ->capture_default_str();
  cmd->add_option("--frames", args->frames, "Number of sweeps (rosette: integration windows)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--motion", args->motion, "static, walk (~1.2 m/s) or drive (4-8 m/s) during the sequence")
      ->capture_default_str();
  cmd->add_option("--image-frame", args->image_frame, "Sweep taken with the image (default frames / 2)");
  cmd->add_option("--movers", args->movers, "Number of people and cars moving through the view")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--integration", args->integration, "Rosette LiDAR: seconds per frame (240k points/s)")
      ->check(CLI::Range(0.001, 60.0))
      ->capture_default_str();
  cmd->add_option("--azimuth-window", args->azimuth_window,
                  "Spinning LiDARs: fire only from FROM to TO degrees of azimuth (counter-clockwise from LiDAR x), as the "
                  "sensors' azimuth window settings do")
      ->expected(2)
      ->delimiter(',');
  cmd->add_option("--image-scale", args->image_scale, "Resize the camera (and its intrinsics) by this factor")
      ->check(CLI::Range(0.01, 4.0))
      ->capture_default_str();
  cmd->add_option("--width", args->width, "Image width in pixels (wins over --image-scale; height follows)");
  cmd->add_option("--preview", args->preview,
                  "Also write this PNG: the image beside the LiDAR intensity image seen through the camera (400 px each)");
  cmd->add_flag("--noise-free", args->noise_free,
                "No sensor noise, vignetting, mixed points or random dropouts (for geometric checks)");
  cmd->callback([args, min_overlap] {
    args->min_overlap_given = min_overlap->count() > 0;
    run(*args);
  });
}

}  // namespace raves::cli
