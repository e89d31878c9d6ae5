// Extracted clouds: a PointCloud2 whose layout PCD holds as it is has its rows copied into the PCD, and the file
// reads back to exactly the cloud the conversion point by point gives — with and without intensity, ring and
// time, padding between fields and after rows, integer and float64 fields, absolute and relative times, NaN,
// infinite and out-of-float-range points. Layouts PCD cannot hold as they are take the conversion instead.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "raves/bag/bag_messages.hpp"
#include "raves/bag/cloud_pcd.hpp"
#include "raves/bag/extract.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "sample_recording.hpp"

using namespace raves;

namespace {

struct Layout {
  std::string topic;
  std::vector<test::TestField> fields;
  std::uint32_t point_step, width, height;
  std::uint32_t row_step = 0;  ///< 0: packed rows
  bool copied = true;          ///< PCD holds the layout as it is
};

template <typename T>
void put(std::string& data, std::size_t at, T v) {
  std::memcpy(data.data() + at, &v, sizeof v);
}

// Distinct values per point and field; float fields now and then NaN, infinite or (float64) beyond float's range.
void putValue(std::string& data, std::size_t at, const test::TestField& f, std::size_t field, std::size_t i) {
  const bool time = f.name == "t" || f.name == "time";
  double v = time ? (f.datatype == 8 ? 1.7e9 + 1e-5 * double(i) : double(i * 1000 + 7)) : 0.37 * double(i) + 3.1 * double(field) + 0.125;
  if (f.datatype == 7 || f.datatype == 8) {
    const std::size_t k = i + 3 * field;
    if (k % 17 == 0) v = std::numeric_limits<double>::quiet_NaN();
    else if (k % 23 == 0) v = -std::numeric_limits<double>::infinity();
    else if (f.datatype == 8 && k % 29 == 0) v = 1e39;
  }
  switch (f.datatype) {
    case 2: return put(data, at, std::uint8_t(std::uint64_t(v) % 256));
    case 4: return put(data, at, std::uint16_t(std::uint64_t(v) % 65536));
    case 6: return put(data, at, std::uint32_t(v));
    case 7: return put(data, at, float(v));
    case 8: return put(data, at, v);
  }
  FAIL() << "datatype " << int(f.datatype);
}

std::string cloudData(const Layout& l) {
  const std::uint32_t row_step = l.row_step ? l.row_step : l.point_step * l.width;
  std::string data(std::size_t(row_step) * l.height, char(0xAB));  // padding bytes hold garbage
  for (std::uint32_t r = 0; r < l.height; ++r)
    for (std::uint32_t c = 0; c < l.width; ++c)
      for (std::size_t f = 0; f < l.fields.size(); ++f)
        for (std::uint32_t e = 0; e < l.fields[f].count; ++e)
          putValue(data, std::size_t(r) * row_step + c * l.point_step + l.fields[f].offset + 4 * e, l.fields[f], f,
                   std::size_t(r) * l.width + c);
  return data;
}

std::vector<Layout> layouts() {
  return {
      {"/xyzi_packed", {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 12, 7}}, 16, 40, 1},
      {"/xyz_only", {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}}, 12, 30, 1},
      {"/velodyne", {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 16, 7}, {"ring", 20, 4}, {"time", 24, 7}}, 32, 16, 3},
      {"/ouster",
       {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 16, 7}, {"t", 20, 6}, {"reflectivity", 24, 4},
        {"ring", 26, 2}, {"ambient", 28, 4}, {"range", 32, 6}},
       48, 8, 4},
      {"/float64_absolute_time", {{"x", 0, 8}, {"y", 8, 8}, {"z", 16, 8}, {"intensity", 24, 8}, {"time", 32, 8}}, 40, 50, 1},
      {"/organised_row_padding", {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 12, 7}, {"ring", 16, 4}}, 20, 7, 5,
       7 * 20 + 12},
      {"/uint8_intensity_odd_step", {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 12, 2}}, 13, 25, 1},
      {"/fields_out_of_order", {{"y", 4, 7}, {"x", 0, 7}, {"z", 8, 7}}, 12, 20, 1, 0, false},
      {"/array_field", {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"normal", 12, 7, 3}}, 24, 20, 1, 0, false},
  };
}

void expectSameCloud(const PointCloud& a, const PointCloud& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.points[i], b.points[i]) << what << " point " << i;
  EXPECT_EQ(a.intensity, b.intensity) << what;
  EXPECT_EQ(a.ring, b.ring) << what;
  EXPECT_EQ(a.time, b.time) << what;
}

std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CloudPcd, CopiedRowsReadBackAsTheConvertedCloud) {
  const auto dir = test::scratchDir();
  std::vector<test::TestMessage> messages;
  for (const Layout& l : layouts())
    messages.push_back({l.topic, "sensor_msgs/PointCloud2", test::kT0,
                        test::pointCloud2(test::Wire::Ros1, test::kT0, l.width, l.height, l.fields, l.point_step,
                                          cloudData(l), false, l.row_step)});
  test::writeRos1Bag(dir / "layouts.bag", messages, "lz4");
  const auto bag = openBag(dir / "layouts.bag");
  std::map<std::string, Layout> by_topic;
  for (const Layout& l : layouts()) by_topic[l.topic] = l;

  std::size_t visited = 0;
  bag->read({}, [&](const BagMessage& m) {
    const Layout& l = by_topic.at(m.topic->name);
    ++visited;
    const CloudPcd pcd = cloudPcd(*bag, m);
    EXPECT_EQ(pcd.copied, l.copied) << l.topic;
    const DecodedCloud converted = decodeCloud(*bag, m);
    EXPECT_LT(converted.cloud.size(), std::size_t(l.width) * l.height) << l.topic << ": some points must be dropped";
    EXPECT_GT(converted.cloud.size(), std::size_t(l.width) * l.height / 4) << l.topic;
    EXPECT_EQ(pcd.points, converted.cloud.size()) << l.topic;
    const auto path = dir / (l.topic.substr(1) + ".pcd");
    pcd.write(path);
    expectSameCloud(readPointCloud(path), converted.cloud, l.topic);

    const auto slow = dir / (l.topic.substr(1) + "_converted.pcd");
    writePcd(slow, converted.cloud);
    expectSameCloud(readPointCloud(slow), converted.cloud, l.topic + " (converted)");
    // Packed float32 x y z intensity is the converted file's own layout: the same bytes.
    if (l.topic == "/xyzi_packed") {
      EXPECT_EQ(fileBytes(path), fileBytes(slow));
    }
    return true;
  });
  EXPECT_EQ(visited, layouts().size());

  // The padding is kept as "_" fields, so every recorded field keeps its offset.
  const std::string velodyne = fileBytes(dir / "velodyne.pcd");
  EXPECT_NE(velodyne.find("FIELDS x y z _ intensity ring _ time _\nSIZE 4 4 4 1 4 2 1 4 1\nTYPE F F F U F U U F U\n"
                          "COUNT 1 1 1 4 1 1 2 1 4\n"),
            std::string::npos)
      << velodyne.substr(0, 200);
  EXPECT_TRUE(readPointCloud(dir / "velodyne.pcd").hasTime());
  EXPECT_TRUE(readPointCloud(dir / "ouster.pcd").hasRing());
}

// In process (the CLI tests run the release binary): every cloud and image written by the background writes
// reads back as decoded from the bag, in recording order.
TEST(CloudPcd, ExtractWritesEveryCloudAndImage) {
  const auto dir = test::scratchDir();
  const auto bag = openBag(test::writeSample(test::Format::McapLz4, dir));
  ExtractOptions options;
  options.out = dir / "out";
  options.topics = {"/lidar/points", "/camera/image"};
  const ExtractSummary summary = extractBag(*bag, options);
  EXPECT_EQ(summary.messages, std::uint64_t(test::kClouds + test::kImages));
  std::ifstream manifest_file(options.out / "manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(manifest_file);
  std::map<std::string, nlohmann::json> files;
  for (const auto& t : manifest["topics"]) files[t["topic"]] = t["messages"];
  std::size_t clouds = 0, images = 0;
  MessageFilter filter;
  filter.topics = {"/lidar/points", "/camera/image"};
  bag->read(filter, [&](const BagMessage& m) {
    if (m.topic->name == "/lidar/points") {
      const auto& entry = files["/lidar/points"][clouds++];
      const PointCloud cloud = readPointCloud(options.out / "lidar_points" / entry["file"].get<std::string>());
      expectSameCloud(cloud, decodeCloud(*bag, m).cloud, entry["file"]);
      EXPECT_EQ(entry["points"], cloud.size());
    } else {
      const auto& entry = files["/camera/image"][images++];
      const ImageU8 image = readImage(options.out / "camera_image" / entry["file"].get<std::string>());
      EXPECT_EQ(image.data, decodeImage(*bag, m).image.data) << entry["file"];
    }
    return true;
  });
  EXPECT_EQ(clouds, std::size_t(test::kClouds));
  EXPECT_EQ(images, std::size_t(test::kImages));
}

}  // namespace
