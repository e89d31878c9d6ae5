#pragma once
// Recorded sensor messages as the library's types: sensor_msgs/PointCloud2 and Livox CustomMsg as PointCloud,
// sensor_msgs/Image and CompressedImage as an 8-bit image, sensor_msgs/CameraInfo as a CameraModel.
#include <cstdint>
#include <memory>
#include <string>

#include "raves/bag/bag_reader.hpp"
#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"
#include "raves/io/point_cloud_io.hpp"

namespace raves {

enum class MessageKind { Cloud, Image, CameraInfo, Unsupported };

/// The kind of a recorded type, ROS 1 or ROS 2 spelling ("sensor_msgs/Image", "sensor_msgs/msg/Image").
MessageKind messageKind(const std::string& type);
const char* kindName(MessageKind kind);  ///< "lidar", "image", "camera_info", "other"
/// sensor_msgs/PointCloud2 in either spelling (the other cloud type is Livox's CustomMsg).
bool isPointCloud2(const std::string& type);

struct DecodedCloud {
  PointCloud cloud;
  std::int64_t stamp_ns = 0;  ///< header stamp
  std::string frame_id;
  CloudReadReport report;     ///< fields, points in the message, non-finite points dropped
};

struct DecodedImage {
  ImageU8 image;  ///< grey or BGR; 16-bit data scaled to 8 bit as readImage does
  std::int64_t stamp_ns = 0;
  std::string frame_id;
  std::string encoding;  ///< as recorded: "mono8", "bayer_rggb8", "jpeg", ...
};

struct DecodedCamera {
  std::unique_ptr<CameraModel> camera;
  std::int64_t stamp_ns = 0;
  std::string frame_id;
};

/// Each throws InputError naming the recording and topic when the message is of another kind, truncated,
/// or holds data the library cannot use (big-endian clouds, unknown pixel encodings, no intrinsics).
DecodedCloud decodeCloud(const BagReader& bag, const BagMessage& message);
DecodedImage decodeImage(const BagReader& bag, const BagMessage& message);
DecodedCamera decodeCamera(const BagReader& bag, const BagMessage& message);
/// The header stamp alone (every supported message begins with a header); cheap, for choosing messages by time.
std::int64_t headerStampNs(const BagReader& bag, const BagMessage& message);

}  // namespace raves
