#pragma once
// `calibrate --bag`: the cloud, image and camera taken from a recording instead of files.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves::cli {

struct BagInputOptions {
  std::string bag, lidar_topic, image_topic, camera_info_topic;
  std::string camera_file;  ///< when given, used instead of a camera_info topic
  double start = 0.0;
  std::optional<double> duration;
};

struct CalibrationInputs {
  PointCloud cloud;
  ImageU8 image;
  std::unique_ptr<CameraModel> camera;
  std::optional<Eigen::Vector3d> lidar_position;  ///< where several sweeps showed their LiDAR, away from the origin
};

/// Reads the recording, logs the topics chosen and the LiDAR-image time offset; several clouds are accumulated
/// when the rig stood still and built into a local map when it moved (mapping::measureRigMotion decides, and the
/// log says which). Throws InputError.
CalibrationInputs loadBagInputs(const BagInputOptions& options);

}  // namespace raves::cli
