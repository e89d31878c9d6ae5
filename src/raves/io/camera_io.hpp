#pragma once
// Camera intrinsics files, detected by content:
//  - ROS camera_info YAML (image_width, image_height, camera_matrix, distortion_model plumb_bob /
//    rational_polynomial / equidistant, distortion_coefficients);
//  - OpenCV FileStorage YAML (camera_matrix, distortion_coefficients, image_width / image_height);
//  - plain JSON {"model": "pinhole"|"fisheye"|"equirectangular", "width", "height", "K": 3x3,
//    "distortion_model": "radtan"|"equidistant"|"none", "D": [...]} (the form ../shared/data/cases.json uses);
//  - KITTI object calibration text (K from P2) and OpenCalib calib.txt (K, D): neither has an image size,
//    so the size must be given.
// Distortion models other than those above (and "none") are an InputError, as are non-positive focal lengths.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "raves/core/camera.hpp"

namespace raves {

struct ImageSize {
  int width = 0;
  int height = 0;
};

/// Reads a camera file. `image_size` fills in a size the file lacks; when the file has one and it differs,
/// that is an InputError (the intrinsics belong to another image).
std::unique_ptr<CameraModel> readCamera(const std::filesystem::path& path,
                                        std::optional<ImageSize> image_size = std::nullopt);
/// A camera from intrinsics already parsed (e.g. a recorded sensor_msgs/CameraInfo): K row-major 3x3, the
/// distortion model as ROS names it, its coefficients. The same checks as the file readers; throws InputError.
std::unique_ptr<CameraModel> cameraFromIntrinsics(const std::string& source, ImageSize size, const double (&K)[9],
                                                  const std::string& distortion_model, const std::vector<double>& D);
/// The plain-JSON form, from text (used for cases.json entries too).
std::unique_ptr<CameraModel> cameraFromJsonText(const std::string& json_text, const std::string& source = "json");
/// ROS camera_info YAML, which every reader above accepts back.
void writeCameraInfoYaml(const std::filesystem::path& path, const CameraModel& camera);

/// Throws InputError naming `image_source` when the image size differs from the camera's.
void checkImageMatchesCamera(const std::string& image_source, ImageSize image, const CameraModel& camera);

}  // namespace raves
