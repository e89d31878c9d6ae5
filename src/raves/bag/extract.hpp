#pragma once
// `raves-calib extract`: a recording's sensor messages as the files the other commands read — clouds as PCD,
// images as PNG, camera_info as camera.yaml — one directory per topic, and manifest.json listing them.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "raves/bag/bag_reader.hpp"
#include "raves/bag/bag_window.hpp"

namespace raves {

struct ExtractOptions {
  std::filesystem::path out;
  std::vector<std::string> topics;  ///< empty: every lidar, image and camera_info topic
  BagWindow window;
};

struct ExtractSummary {
  std::uint64_t messages = 0;       ///< messages written
  std::uint64_t message_bytes = 0;  ///< their serialised size
};

/// Writes into `options.out` (created when missing). A requested topic that is absent or of a type that
/// cannot be extracted is an InputError naming the recording, before anything is written.
ExtractSummary extractBag(BagReader& bag, const ExtractOptions& options);

/// The directory name for a topic: "/camera/image_raw" -> "camera_image_raw".
std::string topicDirectory(const std::string& topic);

}  // namespace raves
