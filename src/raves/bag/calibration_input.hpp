#pragma once
// What `calibrate --bag` needs from a recording: the LiDAR, image and camera_info topics (chosen automatically
// when there is one of each kind), the clouds of a time window, and the image nearest the LiDAR time.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "raves/bag/bag_reader.hpp"
#include "raves/bag/bag_window.hpp"
#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

struct BagTopics {
  std::string lidar, image, camera_info;  ///< empty: choose (camera_info only when `with_camera_info`)
};

/// The topics to use: those given (each must exist and be of its kind), the rest the only topic of their kind.
/// When a kind has no topic or several, InputError naming the recording and listing the candidates.
BagTopics chooseTopics(const BagReader& bag, const BagTopics& given, bool with_camera_info);

struct BagCalibrationInput {
  BagTopics topics;
  std::vector<PointCloud> sweeps;           ///< the window's clouds in recording order
  std::vector<std::int64_t> sweep_stamps_ns;  ///< their header stamps
  std::size_t image_sweep = 0;              ///< the sweep whose stamp is nearest the image's
  ImageU8 image;                            ///< the image whose stamp is nearest the window's middle cloud
  std::unique_ptr<CameraModel> camera;      ///< from the first camera_info message (when asked for)
  std::int64_t lidar_stamp_ns = 0;          ///< the stamp of the image sweep
  std::int64_t image_stamp_ns = 0;
  double time_offset_s() const { return double(image_stamp_ns - lidar_stamp_ns) * 1e-9; }
};

/// Reads the chosen topics. With no duration the window holds just the first cloud at or after its start.
/// Throws InputError naming the recording when the window has no cloud or the recording has no image.
BagCalibrationInput loadCalibrationInput(BagReader& bag, const BagTopics& given, const BagWindow& window,
                                         bool with_camera_info);

}  // namespace raves
