#include "raves/bag/bag_messages.hpp"

#include <opencv2/imgproc.hpp>

#include "raves/bag/ros_messages.hpp"
#include "raves/core/error.hpp"
#include "raves/core/opencv_bridge.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/cloud_assembler.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/scalar_type.hpp"

namespace raves {

using namespace bag_detail;

namespace {

/// "pkg/msg/Name" and "pkg/Name" alike as "pkg/Name".
std::string rosOneSpelling(const std::string& type) {
  const auto at = type.find("/msg/");
  return at == std::string::npos ? type : type.substr(0, at) + "/" + type.substr(at + 5);
}

bool isLivox(const std::string& type) {
  return type == "livox_ros_driver/CustomMsg" || type == "livox_ros_driver2/CustomMsg";
}

std::string sourceOf(const BagReader& bag, const BagMessage& m) { return bag.source() + ": topic " + m.topic->name; }

std::unique_ptr<WireReader> wire(const BagReader& bag, const BagMessage& m, MessageKind expected) {
  if (messageKind(m.topic->type) != expected)
    throw InputError(bag.source(), "topic " + m.topic->name + " has type " + m.topic->type + ", not a " +
                                       kindName(expected) + " message");
  return makeWireReader(m.topic->wire, m.data, sourceOf(bag, m));
}

std::optional<io_detail::ScalarType> pointFieldType(std::uint8_t datatype) {
  using T = io_detail::ScalarType;
  switch (datatype) {
    case 1: return T{T::Signed, 1};
    case 2: return T{T::Unsigned, 1};
    case 3: return T{T::Signed, 2};
    case 4: return T{T::Unsigned, 2};
    case 5: return T{T::Signed, 4};
    case 6: return T{T::Unsigned, 4};
    case 7: return T{T::Float, 4};
    case 8: return T{T::Float, 8};
  }
  return std::nullopt;
}

DecodedCloud fromPointCloud2(const PointCloud2Msg& m, const std::string& source) {
  if (m.is_bigendian) throw InputError(source, "big-endian point clouds are not supported");
  std::vector<std::string> names;
  std::vector<io_detail::ScalarType> types;
  for (const auto& f : m.fields) {
    const auto type = pointFieldType(f.datatype);
    if (!type) throw InputError(source, "field " + f.name + " has unknown datatype " + std::to_string(f.datatype));
    if (std::uint64_t(f.offset) + type->size > m.point_step)
      throw InputError(source, "field " + f.name + " lies outside the point (point_step " + std::to_string(m.point_step) + ")");
    names.push_back(f.name);
    types.push_back(*type);
  }
  const auto roles = io_detail::assignRoles(names);
  bool integer_time = false;
  for (std::size_t i = 0; i < roles.size(); ++i)
    if (roles[i] == io_detail::FieldRole::Time) integer_time = types[i].isInteger();
  io_detail::CloudAssembler assembler(source, roles, integer_time);
  const std::uint64_t points = std::uint64_t(m.width) * m.height;
  if (points > 0) {
    const std::uint64_t needed = std::uint64_t(m.height - 1) * m.row_step + std::uint64_t(m.width) * m.point_step;
    if (m.row_step < std::uint64_t(m.width) * m.point_step || needed > m.data.size())
      throw InputError(source, "the cloud's data (" + std::to_string(m.data.size()) + " bytes) is shorter than " +
                                   std::to_string(m.width) + "x" + std::to_string(m.height) + " points need");
  }
  assembler.reserve(points, points);
  struct Used {
    int role;
    io_detail::ScalarType type;
    std::uint32_t offset;
  };
  std::vector<Used> used;  // only the fields that feed a channel, so the per-point loop skips nothing
  for (std::size_t f = 0; f < roles.size(); ++f)
    if (roles[f] != io_detail::FieldRole::None) used.push_back({int(roles[f]), types[f], m.fields[f].offset});
  std::array<double, io_detail::kRoleCount> values{};
  for (std::uint32_t row = 0; row < m.height; ++row)
    for (std::uint32_t col = 0; col < m.width; ++col) {
      const char* point = m.data.data() + std::size_t(row) * m.row_step + std::size_t(col) * m.point_step;
      for (const Used& u : used) values[u.role] = u.type.decode(point + u.offset);
      assembler.add(values);
    }
  DecodedCloud out;
  out.cloud = assembler.finish("sensor_msgs/PointCloud2", names, &out.report);
  out.stamp_ns = m.stamp_ns;
  out.frame_id = m.frame_id;
  return out;
}

DecodedCloud fromLivox(const LivoxCustomMsg& m, const std::string& source) {
  using R = io_detail::FieldRole;
  const std::vector<R> roles = {R::Time, R::X, R::Y, R::Z, R::Intensity, R::Ring};
  io_detail::CloudAssembler assembler(source, roles, /*integer_time=*/true);
  assembler.reserve(m.points.size(), m.points.size());
  for (const auto& p : m.points)
    assembler.add({double(p.x), double(p.y), double(p.z), double(p.reflectivity), double(p.line), double(p.offset_time)});
  DecodedCloud out;
  out.cloud = assembler.finish("livox CustomMsg", {"offset_time", "x", "y", "z", "reflectivity", "line"}, &out.report);
  out.stamp_ns = m.stamp_ns;
  out.frame_id = m.frame_id;
  return out;
}

/// Raw pixels by ROS encoding name, with the OpenCV conversion that makes them grey or BGR.
ImageU8 fromRawImage(const ImageMsg& m, const std::string& source) {
  const std::string& e = m.encoding;
  int depth_bytes = 1, channels = 1, conversion = -1;
  if (e == "mono8" || e == "8UC1") {
  } else if (e == "mono16" || e == "16UC1") depth_bytes = 2;
  else if (e == "bgr8" || e == "8UC3") channels = 3;
  else if (e == "rgb8") channels = 3, conversion = cv::COLOR_RGB2BGR;
  else if (e == "bgra8" || e == "8UC4") channels = 4, conversion = cv::COLOR_BGRA2BGR;
  else if (e == "rgba8") channels = 4, conversion = cv::COLOR_RGBA2BGR;
  // ROS names the Bayer pattern by its first row; OpenCV by the second row's middle pixels.
  else if (e == "bayer_rggb8") conversion = cv::COLOR_BayerBG2BGR;
  else if (e == "bayer_bggr8") conversion = cv::COLOR_BayerRG2BGR;
  else if (e == "bayer_gbrg8") conversion = cv::COLOR_BayerGR2BGR;
  else if (e == "bayer_grbg8") conversion = cv::COLOR_BayerGB2BGR;
  else
    throw InputError(source, "unsupported image encoding '" + e +
                                 "' (mono8, mono16, rgb8, bgr8, rgba8, bgra8 or bayer_*8)");
  const std::uint64_t row_bytes = std::uint64_t(m.width) * channels * depth_bytes;
  if (m.width == 0 || m.height == 0 || m.width > 100000 || m.height > 100000)
    throw InputError(source, "implausible image size " + std::to_string(m.width) + "x" + std::to_string(m.height));
  if (m.step < row_bytes || std::uint64_t(m.step) * m.height > m.data.size())
    throw InputError(source, "the image data is shorter than " + std::to_string(m.height) + " rows of " +
                                 std::to_string(m.step) + " bytes");
  const int type = CV_MAKETYPE(depth_bytes == 2 ? CV_16U : CV_8U, channels);
  cv::Mat view(int(m.height), int(m.width), type, const_cast<char*>(m.data.data()), m.step);
  if (depth_bytes == 2) {
    ImageU16 wide = fromMat<std::uint16_t>(view);
    if (m.is_bigendian)
      for (auto& v : wide.data) v = std::uint16_t((v >> 8) | (v << 8));
    return to8Bit(wide);
  }
  if (conversion < 0) return fromMat<std::uint8_t>(view);
  cv::Mat converted;
  cv::cvtColor(view, converted, conversion);
  return fromMat<std::uint8_t>(converted);
}

}  // namespace

MessageKind messageKind(const std::string& type) {
  const std::string t = rosOneSpelling(type);
  if (isPointCloud2(t) || isLivox(t)) return MessageKind::Cloud;
  if (t == "sensor_msgs/Image" || t == "sensor_msgs/CompressedImage") return MessageKind::Image;
  if (t == "sensor_msgs/CameraInfo") return MessageKind::CameraInfo;
  return MessageKind::Unsupported;
}

bool isPointCloud2(const std::string& type) { return rosOneSpelling(type) == "sensor_msgs/PointCloud2"; }

const char* kindName(MessageKind kind) {
  switch (kind) {
    case MessageKind::Cloud: return "lidar";
    case MessageKind::Image: return "image";
    case MessageKind::CameraInfo: return "camera_info";
    case MessageKind::Unsupported: break;
  }
  return "other";
}

DecodedCloud decodeCloud(const BagReader& bag, const BagMessage& message) {
  auto in = wire(bag, message, MessageKind::Cloud);
  if (isLivox(rosOneSpelling(message.topic->type))) return fromLivox(readLivoxCustom(*in), in->source());
  return fromPointCloud2(readPointCloud2(*in), in->source());
}

DecodedImage decodeImage(const BagReader& bag, const BagMessage& message) {
  auto in = wire(bag, message, MessageKind::Image);
  DecodedImage out;
  if (rosOneSpelling(message.topic->type) == "sensor_msgs/CompressedImage") {
    const CompressedImageMsg m = readCompressedImage(*in);
    out.image = decodeImage(in->source(), m.data);
    out.stamp_ns = m.stamp_ns;
    out.frame_id = m.frame_id;
    out.encoding = m.format;
    return out;
  }
  const ImageMsg m = bag_detail::readImage(*in);
  out.image = fromRawImage(m, in->source());
  out.stamp_ns = m.stamp_ns;
  out.frame_id = m.frame_id;
  out.encoding = m.encoding;
  return out;
}

DecodedCamera decodeCamera(const BagReader& bag, const BagMessage& message) {
  auto in = wire(bag, message, MessageKind::CameraInfo);
  const CameraInfoMsg m = readCameraInfo(*in);
  if (m.K[0] == 0.0 && m.K[4] == 0.0) throw InputError(in->source(), "the camera_info is uncalibrated (K is zero)");
  if (m.binning_x > 1 || m.binning_y > 1) throw InputError(in->source(), "binned camera_info is not supported");
  DecodedCamera out;
  out.camera = cameraFromIntrinsics(in->source(), ImageSize{int(m.width), int(m.height)}, m.K, m.distortion_model, m.D);
  out.stamp_ns = m.stamp_ns;
  out.frame_id = m.frame_id;
  return out;
}

std::int64_t headerStampNs(const BagReader& bag, const BagMessage& message) {
  if (messageKind(message.topic->type) == MessageKind::Unsupported)
    throw InputError(bag.source(), "topic " + message.topic->name + " has unsupported type " + message.topic->type);
  return makeWireReader(message.topic->wire, message.data, sourceOf(bag, message))->header(nullptr);
}

}  // namespace raves
