#pragma once
// A small recording with every supported message kind and known values, written in any of the formats.
#include <opencv2/imgcodecs.hpp>

#include <cmath>

#include "bag_writers.hpp"
#include "test_support.hpp"

namespace raves::test {

enum class Format { Ros1None, Ros1Bz2, Ros1Lz4, McapNone, McapLz4, McapZstd, McapUnchunked, McapNoSummary, Ros2Sqlite, Ros2SqliteZstd };

inline const char* formatName(Format f) {
  switch (f) {
    case Format::Ros1None: return "Ros1None";
    case Format::Ros1Bz2: return "Ros1Bz2";
    case Format::Ros1Lz4: return "Ros1Lz4";
    case Format::McapNone: return "McapNone";
    case Format::McapLz4: return "McapLz4";
    case Format::McapZstd: return "McapZstd";
    case Format::McapUnchunked: return "McapUnchunked";
    case Format::McapNoSummary: return "McapNoSummary";
    case Format::Ros2Sqlite: return "Ros2Sqlite";
    case Format::Ros2SqliteZstd: return "Ros2SqliteZstd";
  }
  return "?";
}

inline bool isRos1(Format f) { return f == Format::Ros1None || f == Format::Ros1Bz2 || f == Format::Ros1Lz4; }

constexpr std::int64_t kT0 = 1700000000LL * 1000000000LL;  // recording start, ns
constexpr int kClouds = 4, kImages = 3;
constexpr double kK[9] = {500, 0, 320, 0, 505, 240, 0, 0, 1};

/// The value of field `f` (0 x, 1 y, 2 z, 3 intensity) of point `i` in cloud `c`.
inline float cloudValue(int c, int i, int f) { return float(c) + 0.25f * float(i) + 10.0f * float(f) + 0.125f; }
inline std::int64_t cloudStamp(int c) { return kT0 + std::int64_t(c) * 100000000 + 5000; }       // 10 Hz
inline std::int64_t imageStamp(int k) { return kT0 + std::int64_t(k) * 140000000 + 20000000; }   // ~7 Hz
/// 4x3 mono8 with a row step of 5 (one byte of padding per row).
inline std::string monoPixels(int k) {
  std::string p;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) p += char(10 * k + 4 * y + x);
    p += char(0xEE);
  }
  return p;
}
constexpr int kCloudPoints = 6;  // the last one is NaN and is dropped

inline std::vector<TestMessage> sampleMessages(Wire wire) {
  const bool r1 = wire == Wire::Ros1;
  auto type = [&](const std::string& pkg, const std::string& name) { return pkg + (r1 ? "/" : "/msg/") + name; };
  std::vector<TestMessage> m;
  const std::vector<TestField> fields = {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 12, 7}, {"ring", 16, 4}, {"t", 20, 6}};
  for (int c = 0; c < kClouds; ++c) {
    std::string data(24 * kCloudPoints, '\0');
    for (int i = 0; i < kCloudPoints; ++i) {
      for (int f = 0; f < 4; ++f) {
        const float v = i == kCloudPoints - 1 && f == 0 ? NAN : cloudValue(c, i, f);
        std::memcpy(&data[24 * i + 4 * f], &v, 4);
      }
      const std::uint16_t ring = std::uint16_t(i % 3);
      const std::uint32_t t_ns = std::uint32_t(1000 * i);
      std::memcpy(&data[24 * i + 16], &ring, 2);
      std::memcpy(&data[24 * i + 20], &t_ns, 4);
    }
    m.push_back({"/lidar/points", type("sensor_msgs", "PointCloud2"), cloudStamp(c) + 1000000,
                 pointCloud2(wire, cloudStamp(c), kCloudPoints, 1, fields, 24, data)});
  }
  for (int k = 0; k < kImages; ++k) {
    m.push_back({"/camera/image", type("sensor_msgs", "Image"), imageStamp(k) + 2000000,
                 rawImage(wire, imageStamp(k), 4, 3, "mono8", 5, monoPixels(k))});
    m.push_back({"/camera/camera_info", type("sensor_msgs", "CameraInfo"), imageStamp(k) + 2000000,
                 cameraInfo(wire, imageStamp(k), 640, 480, kK, "plumb_bob", {0.1, -0.05, 0.001, 0.002, 0.0})});
  }
  std::vector<uchar> png;
  const cv::Mat colour(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::imencode(".png", colour, png);
  m.push_back({"/camera/compressed", type("sensor_msgs", "CompressedImage"), kT0 + 50000000,
               compressedImage(wire, kT0 + 50000000, "png", std::string(png.begin(), png.end()))});
  m.push_back({"/livox/lidar", r1 ? "livox_ros_driver/CustomMsg" : "livox_ros_driver2/msg/CustomMsg", kT0 + 60000000,
               livoxCustom(wire, kT0 + 60000000, {{100, 1.5f, -2.0f, 0.5f, 42, 0, 3}, {2000, 3.0f, 1.0f, -0.25f, 7, 0, 5}})});
  m.push_back({"/rosout", type("rosgraph_msgs", "Log"), kT0 + 70000000, std::string(r1 ? "" : "\x00\x01\x00\x00", r1 ? 0 : 4) + "xxxx"});
  std::stable_sort(m.begin(), m.end(), [](const TestMessage& a, const TestMessage& b) { return a.time_ns < b.time_ns; });
  return m;
}

/// Writes the sample recording in `format` under `dir`; returns the path to open.
inline std::filesystem::path writeSample(Format format, const std::filesystem::path& dir) {
  const auto messages = sampleMessages(isRos1(format) ? Wire::Ros1 : Wire::Cdr);
  switch (format) {
    case Format::Ros1None: writeRos1Bag(dir / "s.bag", messages, "", 400); return dir / "s.bag";
    case Format::Ros1Bz2: writeRos1Bag(dir / "s.bag", messages, "bz2", 400); return dir / "s.bag";
    case Format::Ros1Lz4: writeRos1Bag(dir / "s.bag", messages, "lz4", 400); return dir / "s.bag";
    case Format::McapNone: writeMcap(dir / "s.mcap", messages, ""); return dir / "s.mcap";
    case Format::McapLz4: writeMcap(dir / "s.mcap", messages, "lz4"); return dir / "s.mcap";
    case Format::McapZstd: writeMcap(dir / "s.mcap", messages, "zstd"); return dir / "s.mcap";
    case Format::McapUnchunked: writeMcap(dir / "s.mcap", messages, "", false, true); return dir / "s.mcap";
    case Format::McapNoSummary: writeMcap(dir / "s.mcap", messages, "zstd", true, false); return dir / "s.mcap";
    case Format::Ros2Sqlite: writeRos2Sqlite(dir / "s_ros2", messages); return dir / "s_ros2";
    case Format::Ros2SqliteZstd: writeRos2Sqlite(dir / "s_ros2", messages, true); return dir / "s_ros2";
  }
  return {};
}

}  // namespace raves::test
