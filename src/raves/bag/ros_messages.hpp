#pragma once
// The sensor messages a calibration needs, as recorded (field names follow the ROS definitions), decoded from
// either wire format. Byte fields are views into the message and live as long as it does (internal).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "raves/bag/wire_reader.hpp"

namespace raves::bag_detail {

struct PointFieldMsg {
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;  ///< 1 INT8, 2 UINT8, 3 INT16, 4 UINT16, 5 INT32, 6 UINT32, 7 FLOAT32, 8 FLOAT64
  std::uint32_t count = 1;
};

struct PointCloud2Msg {
  std::int64_t stamp_ns = 0;
  std::string frame_id;
  std::uint32_t height = 0, width = 0;
  std::vector<PointFieldMsg> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0, row_step = 0;
  std::string_view data;
  bool is_dense = false;
};

struct ImageMsg {
  std::int64_t stamp_ns = 0;
  std::string frame_id;
  std::uint32_t height = 0, width = 0;
  std::string encoding;
  bool is_bigendian = false;
  std::uint32_t step = 0;
  std::string_view data;
};

struct CompressedImageMsg {
  std::int64_t stamp_ns = 0;
  std::string frame_id;
  std::string format;
  std::string_view data;
};

struct CameraInfoMsg {
  std::int64_t stamp_ns = 0;
  std::string frame_id;
  std::uint32_t height = 0, width = 0;
  std::string distortion_model;
  std::vector<double> D;
  double K[9] = {}, R[9] = {}, P[12] = {};
  std::uint32_t binning_x = 0, binning_y = 0;
};

/// Livox's livox_ros_driver(2)/CustomMsg: one frame of points with per-point offsets from `timebase`.
struct LivoxCustomMsg {
  struct Point {
    std::uint32_t offset_time = 0;  ///< ns after timebase
    float x = 0, y = 0, z = 0;
    std::uint8_t reflectivity = 0, tag = 0, line = 0;
  };
  std::int64_t stamp_ns = 0;
  std::string frame_id;
  std::uint64_t timebase = 0;
  std::uint8_t lidar_id = 0;
  std::vector<Point> points;
};

PointCloud2Msg readPointCloud2(WireReader& in);
ImageMsg readImage(WireReader& in);
CompressedImageMsg readCompressedImage(WireReader& in);
CameraInfoMsg readCameraInfo(WireReader& in);
LivoxCustomMsg readLivoxCustom(WireReader& in);

}  // namespace raves::bag_detail
