#include "calibrate_bag_input.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "dense_cloud.hpp"
#include "raves/bag/calibration_input.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/mapping/rig_motion.hpp"

namespace raves::cli {

namespace {

/// The sweep period from the stamps (the median spacing), for deskewing; 0.1 s when there is one sweep.
double sweepPeriod(const std::vector<std::int64_t>& stamps) {
  std::vector<double> spacing;
  for (std::size_t k = 1; k < stamps.size(); ++k) spacing.push_back(double(stamps[k] - stamps[k - 1]) * 1e-9);
  if (spacing.empty()) return 0.1;
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  return spacing[spacing.size() / 2] > 0 ? spacing[spacing.size() / 2] : 0.1;
}

/// The window's sweeps as one cloud: accumulated when the rig stood still, else a local map in the frame of
/// the sweep taken with the image.
PointCloud windowCloud(BagCalibrationInput& input, const Eigen::Vector3d& lidar_position) {
  std::vector<PointCloud>& sweeps = input.sweeps;
  if (sweeps.size() == 1) return std::move(sweeps.front());
  const mapping::RigMotion motion = mapping::measureRigMotion(sweeps.front(), sweeps.back());
  const std::string apart = motion.registered ? fmt::format("{:.1f} cm and {:.2f} deg apart", 100 * motion.translation_m,
                                                            motion.rotation_deg)
                                              : std::string("too far apart to register");
  if (!motion.moving) {
    spdlog::info("static rig (first and last sweep {}): accumulating {} sweeps", apart, sweeps.size());
    return accumulateScans(std::move(sweeps), lidar_position);
  }
  spdlog::info("moving rig (first and last sweep {}): building a local map of {} sweeps in the frame of sweep {}",
               apart, sweeps.size(), input.image_sweep);
  mapping::LocalMapOptions options;
  options.reference_sweep = int(input.image_sweep);
  options.timing.period_s = sweepPeriod(input.sweep_stamps_ns);
  return buildMap(std::move(sweeps), options, lidar_position).cloud;
}

}  // namespace

CalibrationInputs loadBagInputs(const BagInputOptions& options) {
  const auto bag = openBag(options.bag);
  const bool with_camera_info = options.camera_file.empty();
  BagCalibrationInput input = loadCalibrationInput(
      *bag, {options.lidar_topic, options.image_topic, options.camera_info_topic}, {options.start, options.duration},
      with_camera_info);
  spdlog::info("{}: {} cloud(s) from {}, image from {}{}", options.bag, input.sweeps.size(), input.topics.lidar,
               input.topics.image, with_camera_info ? ", camera from " + input.topics.camera_info : std::string());
  spdlog::info("image - LiDAR time offset: {:+.3f} s (sweep {})", input.time_offset_s(), input.image_sweep);
  const std::optional<Eigen::Vector3d> lidar_position = lidarAwayFromOrigin(input.sweeps);
  CalibrationInputs inputs{windowCloud(input, lidar_position.value_or(Eigen::Vector3d::Zero())),
                           std::move(input.image), std::move(input.camera), lidar_position};
  spdlog::info("cloud for the calibration: {} points", inputs.cloud.size());
  if (!with_camera_info) inputs.camera = readCamera(options.camera_file, ImageSize{inputs.image.width, inputs.image.height});
  checkImageMatchesCamera(options.bag + " (" + input.topics.image + ")", {inputs.image.width, inputs.image.height},
                          *inputs.camera);
  return inputs;
}

}  // namespace raves::cli
