// Every format, compressed and not, read back exactly: topics, counts, times, points, fields, pixels, intrinsics.
#include <gtest/gtest.h>

#include "raves/bag/bag_messages.hpp"
#include "raves/bag/bag_reader.hpp"
#include "raves/core/error.hpp"
#include "sample_recording.hpp"

using namespace raves;
using test::Format;

namespace {

class EveryFormat : public ::testing::TestWithParam<Format> {};

TEST_P(EveryFormat, TopicsCountsAndTimes) {
  const auto path = test::writeSample(GetParam(), test::scratchDir());
  const auto bag = openBag(path);
  const bool r1 = test::isRos1(GetParam());
  std::vector<std::string> names;
  for (const auto& t : bag->topics()) names.push_back(t.name);
  EXPECT_EQ(names, (std::vector<std::string>{"/camera/camera_info", "/camera/compressed", "/camera/image",
                                            "/lidar/points", "/livox/lidar", "/rosout"}));
  const TopicInfo* points = bag->findTopic("/lidar/points");
  ASSERT_NE(points, nullptr);
  EXPECT_EQ(points->type, r1 ? "sensor_msgs/PointCloud2" : "sensor_msgs/msg/PointCloud2");
  EXPECT_EQ(points->count, std::uint64_t(test::kClouds));
  EXPECT_EQ(points->first_ns, test::cloudStamp(0) + 1000000);
  EXPECT_EQ(points->last_ns, test::cloudStamp(test::kClouds - 1) + 1000000);
  EXPECT_EQ(bag->findTopic("/camera/image")->count, std::uint64_t(test::kImages));
  EXPECT_EQ(bag->findTopic("/livox/lidar")->count, 1u);
  EXPECT_EQ(bag->findTopic("/nothing"), nullptr);
  EXPECT_EQ(bag->startNs(), test::cloudStamp(0) + 1000000);
  EXPECT_EQ(bag->endNs(), test::imageStamp(test::kImages - 1) + 2000000);  // the last camera_info
}

TEST_P(EveryFormat, MessagesDecodeExactly) {
  const auto path = test::writeSample(GetParam(), test::scratchDir());
  const auto bag = openBag(path);
  int clouds = 0, images = 0, cameras = 0, compressed = 0, livox = 0, visited = 0;
  std::int64_t previous = INT64_MIN;
  const auto check = [&](const BagMessage& m) {
    ++visited;
    EXPECT_GE(m.time_ns, previous) << "messages come in recording order";
    previous = m.time_ns;
    const MessageKind kind = messageKind(m.topic->type);
    if (m.topic->name == "/lidar/points") {
      const DecodedCloud d = decodeCloud(*bag, m);
      EXPECT_EQ(d.stamp_ns, test::cloudStamp(clouds));
      EXPECT_EQ(d.frame_id, "lidar");
      EXPECT_EQ(d.report.points_in_file, std::size_t(test::kCloudPoints));
      EXPECT_EQ(d.report.dropped_non_finite, 1u);
      EXPECT_EQ(d.report.fields, (std::vector<std::string>{"x", "y", "z", "intensity", "ring", "t"}));
      EXPECT_EQ(d.cloud.size(), std::size_t(test::kCloudPoints - 1));
      EXPECT_TRUE(d.cloud.hasIntensity() && d.cloud.hasRing() && d.cloud.hasTime());
      for (std::size_t i = 0; i < d.cloud.size(); ++i) {
        EXPECT_EQ(d.cloud.points[i].x(), test::cloudValue(clouds, int(i), 0));
        EXPECT_EQ(d.cloud.points[i].z(), test::cloudValue(clouds, int(i), 2));
        EXPECT_EQ(d.cloud.intensity[i], test::cloudValue(clouds, int(i), 3));
        EXPECT_EQ(d.cloud.ring[i], i % 3);
        EXPECT_DOUBLE_EQ(d.cloud.time[i], 1e-6 * double(i));
      }
      ++clouds;
    } else if (m.topic->name == "/camera/image") {
      const DecodedImage d = decodeImage(*bag, m);
      EXPECT_EQ(d.stamp_ns, test::imageStamp(images));
      EXPECT_EQ(d.encoding, "mono8");
      ASSERT_EQ(d.image.width, 4);
      ASSERT_EQ(d.image.height, 3);
      ASSERT_EQ(d.image.channels, 1);
      for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) EXPECT_EQ(d.image.at(x, y), 10 * images + 4 * y + x);  // row padding skipped
      ++images;
    } else if (m.topic->name == "/camera/camera_info") {
      const DecodedCamera d = decodeCamera(*bag, m);
      const auto* pinhole = dynamic_cast<const PinholeCamera*>(d.camera.get());
      ASSERT_NE(pinhole, nullptr);
      EXPECT_EQ(pinhole->width(), 640);
      EXPECT_EQ(pinhole->K()(1, 1), 505.0);
      EXPECT_EQ(pinhole->K()(0, 2), 320.0);
      EXPECT_EQ(pinhole->distortion(), (std::vector<double>{0.1, -0.05, 0.001, 0.002, 0.0}));
      ++cameras;
    } else if (m.topic->name == "/camera/compressed") {
      const DecodedImage d = decodeImage(*bag, m);
      ASSERT_EQ(d.image.channels, 3);
      EXPECT_EQ(d.image.width, 3);
      EXPECT_EQ(d.image.at(2, 1, 0), 10);
      EXPECT_EQ(d.image.at(2, 1, 2), 30);
      ++compressed;
    } else if (m.topic->name == "/livox/lidar") {
      const DecodedCloud d = decodeCloud(*bag, m);
      ASSERT_EQ(d.cloud.size(), 2u);
      EXPECT_EQ(d.cloud.points[1], Eigen::Vector3f(3.0f, 1.0f, -0.25f));
      EXPECT_EQ(d.cloud.intensity[0], 42.0f);
      EXPECT_EQ(d.cloud.ring[1], 5);
      EXPECT_DOUBLE_EQ(d.cloud.time[1] - d.cloud.time[0], 1900e-9);
      ++livox;
    } else {
      EXPECT_EQ(kind, MessageKind::Unsupported);
      EXPECT_THROW(decodeCloud(*bag, m), InputError);
    }
  };
  bag->read({}, [&](const BagMessage& m) {
    check(m);
    return true;
  });
  EXPECT_EQ(visited, test::kClouds + 2 * test::kImages + 3);
  EXPECT_EQ(clouds, test::kClouds);
  EXPECT_EQ(images, test::kImages);
  EXPECT_EQ(cameras, test::kImages);
  EXPECT_EQ(compressed, 1);
  EXPECT_EQ(livox, 1);
}

TEST_P(EveryFormat, FilterByTopicAndTime) {
  const auto bag = openBag(test::writeSample(GetParam(), test::scratchDir()));
  MessageFilter filter;
  filter.topics = {"/lidar/points"};
  filter.start_ns = test::cloudStamp(1);
  filter.end_ns = test::cloudStamp(2) + 1000000;
  std::vector<std::int64_t> stamps;
  bag->read(filter, [&](const BagMessage& m) {
    EXPECT_EQ(m.topic->name, "/lidar/points");
    stamps.push_back(decodeCloud(*bag, m).stamp_ns);
    return true;
  });
  EXPECT_EQ(stamps, (std::vector<std::int64_t>{test::cloudStamp(1), test::cloudStamp(2)}));
  int seen = 0;
  bag->read({}, [&](const BagMessage&) { return ++seen < 2; });
  EXPECT_EQ(seen, 2) << "returning false stops the read";
}

INSTANTIATE_TEST_SUITE_P(Bags, EveryFormat,
                         ::testing::Values(Format::Ros1None, Format::Ros1Bz2, Format::Ros1Lz4, Format::McapNone,
                                           Format::McapLz4, Format::McapZstd, Format::McapUnchunked,
                                           Format::McapNoSummary, Format::Ros2Sqlite, Format::Ros2SqliteZstd),
                         [](const auto& info) { return std::string(test::formatName(info.param)); });

TEST(BagMessages, EncodingsAndLayouts) {
  const auto dir = test::scratchDir();
  using test::Wire;
  // rgb8 comes back as BGR; bayer is demosaiced to three channels; a big-endian cloud is refused.
  const std::string rgb = std::string("\x01\x02\x03\x04\x05\x06", 6);
  const std::vector<test::TestField> xyz = {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}};
  const std::vector<test::TestField> xyz64 = {{"x", 0, 8}, {"y", 8, 8}, {"z", 16, 8}, {"intensity", 24, 2}};
  std::string doubles(25, '\0');
  const double coords[3] = {1.0 / 3.0, -2.5, 1e3};
  std::memcpy(doubles.data(), coords, 24);
  doubles[24] = char(200);
  test::writeMcap(dir / "e.mcap",
                  {{"/rgb", "sensor_msgs/msg/Image", 1, test::rawImage(Wire::Cdr, 1, 2, 1, "rgb8", 6, rgb)},
                   {"/bayer", "sensor_msgs/msg/Image", 2, test::rawImage(Wire::Cdr, 2, 2, 2, "bayer_rggb8", 2, "\x50\x60\x70\x80")},
                   {"/big", "sensor_msgs/msg/PointCloud2", 3, test::pointCloud2(Wire::Cdr, 3, 1, 1, xyz, 12, std::string(12, '\0'), true)},
                   {"/f64", "sensor_msgs/msg/PointCloud2", 4, test::pointCloud2(Wire::Cdr, 4, 1, 1, xyz64, 25, doubles)},
                   {"/short", "sensor_msgs/msg/PointCloud2", 5, test::pointCloud2(Wire::Cdr, 5, 3, 1, xyz, 12, std::string(24, '\0'))},
                   {"/yuv", "sensor_msgs/msg/Image", 6, test::rawImage(Wire::Cdr, 6, 2, 1, "yuv422", 4, "abcd")}},
                  "lz4");
  const auto bag = openBag(dir / "e.mcap");
  const auto check = [&](const BagMessage& m) {
    const std::string& t = m.topic->name;
    if (t == "/rgb") {
      const ImageU8 image = decodeImage(*bag, m).image;
      EXPECT_EQ(image.data, (std::vector<std::uint8_t>{3, 2, 1, 6, 5, 4}));
    } else if (t == "/bayer") {
      EXPECT_EQ(decodeImage(*bag, m).image.channels, 3);
    } else if (t == "/f64") {
      const PointCloud cloud = decodeCloud(*bag, m).cloud;
      ASSERT_EQ(cloud.size(), 1u);
      EXPECT_EQ(cloud.points[0], Eigen::Vector3f(float(1.0 / 3.0), -2.5f, 1e3f));
      EXPECT_EQ(cloud.intensity[0], 200.0f);
    } else {
      try {
        t == "/yuv" ? (void)decodeImage(*bag, m) : (void)decodeCloud(*bag, m);
        ADD_FAILURE() << t << " should be refused";
      } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_TRUE(test::contains(what, (dir / "e.mcap").string() + ": topic " + t)) << what;
        const std::string reason = t == "/big" ? "big-endian" : t == "/short" ? "shorter than" : "unsupported image encoding";
        EXPECT_TRUE(test::contains(what, reason)) << what;
      }
    }
  };
  bag->read({}, [&](const BagMessage& m) {
    check(m);
    return true;
  });
}

}  // namespace
