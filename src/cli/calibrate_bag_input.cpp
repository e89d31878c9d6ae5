#include "calibrate_bag_input.hpp"

#include <spdlog/spdlog.h>

#include "raves/bag/calibration_input.hpp"
#include "raves/io/camera_io.hpp"

namespace raves::cli {

CalibrationInputs loadBagInputs(const BagInputOptions& options) {
  const auto bag = openBag(options.bag);
  const bool with_camera_info = options.camera_file.empty();
  BagCalibrationInput input = loadCalibrationInput(
      *bag, {options.lidar_topic, options.image_topic, options.camera_info_topic}, {options.start, options.duration},
      with_camera_info);
  spdlog::info("{}: {} cloud(s) from {} ({} points), image from {}{}", options.bag, input.clouds, input.topics.lidar,
               input.cloud.size(), input.topics.image,
               with_camera_info ? ", camera from " + input.topics.camera_info : std::string());
  spdlog::info("image - LiDAR time offset: {:+.3f} s", input.time_offset_s());
  CalibrationInputs inputs{std::move(input.cloud), std::move(input.image), std::move(input.camera)};
  if (!with_camera_info) inputs.camera = readCamera(options.camera_file, ImageSize{inputs.image.width, inputs.image.height});
  checkImageMatchesCamera(options.bag + " (" + input.topics.image + ")", {inputs.image.width, inputs.image.height},
                          *inputs.camera);
  return inputs;
}

}  // namespace raves::cli
