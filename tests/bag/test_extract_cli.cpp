// End to end: extract writes files that read back to the recorded values; info describes recordings;
// the calibration input picks topics, reads a window's clouds and reports the time offset to the nearest image.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "raves/bag/bag_reader.hpp"
#include "raves/bag/calibration_input.hpp"
#include "raves/core/error.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "sample_recording.hpp"

using namespace raves;
using test::Format;

namespace {

TEST(ExtractCli, WritesCloudsImagesCameraAndManifest) {
  const auto dir = test::scratchDir();
  const auto bag = test::writeSample(Format::Ros1Bz2, dir);
  const auto out = dir / "out";
  const auto run = test::runCli("extract --bag " + bag.string() + " --out " + out.string() + " --start 0.1 --duration 0.25");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream manifest_file(out / "manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(manifest_file);
  std::map<std::string, nlohmann::json> topics;
  for (const auto& t : manifest["topics"]) topics[t["topic"]] = t;
  ASSERT_EQ(topics.size(), 5u);  // everything but /rosout
  EXPECT_EQ(manifest["not_extracted"][0]["topic"], "/rosout");
  // The window [0.1, 0.35] s after the first message (cloud 0 at +0) holds clouds 1..3 and images 1..2.
  const auto& points = topics["/lidar/points"];
  EXPECT_EQ(points["count_in_bag"], test::kClouds);
  ASSERT_EQ(points["written"], 3);
  EXPECT_EQ(points["messages"][0]["stamp_ns"], test::cloudStamp(1));
  const PointCloud cloud = readPointCloud(out / "lidar_points" / points["messages"][0]["file"].get<std::string>());
  ASSERT_EQ(cloud.size(), std::size_t(test::kCloudPoints - 1));
  EXPECT_EQ(cloud.points[2].y(), test::cloudValue(1, 2, 1));
  EXPECT_EQ(cloud.intensity[4], test::cloudValue(1, 4, 3));
  EXPECT_EQ(cloud.ring[2], 2);

  const auto& images = topics["/camera/image"];
  ASSERT_EQ(images["written"], 2);
  const ImageU8 image = readImage(out / "camera_image" / images["messages"][1]["file"].get<std::string>());
  ASSERT_EQ(image.width, 4);
  EXPECT_EQ(image.at(3, 2), 10 * 2 + 4 * 2 + 3);
  const auto camera = readCamera(out / "camera_camera_info" / "camera.yaml");
  EXPECT_EQ(camera->width(), 640);
  EXPECT_EQ(topics["/camera/camera_info"]["written"], 1);
}

TEST(ExtractCli, InfoAndOneLineErrors) {
  const auto dir = test::scratchDir();
  const auto mcap = test::writeSample(Format::McapZstd, dir);
  const auto info = test::runCli("info " + mcap.string());
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_TRUE(test::contains(info.output, "format: mcap (zstd chunks)")) << info.output;
  EXPECT_TRUE(test::contains(info.output, "duration: 0.301 s")) << info.output;
  EXPECT_TRUE(test::contains(info.output, "sensor_msgs/msg/PointCloud2 (lidar): 4 messages over 0.300 s, 10.00 Hz"))
      << info.output;

  const auto absent = test::runCli("extract --bag " + mcap.string() + " --out " + (dir / "o").string() + " --topics /x");
  EXPECT_NE(absent.exit_code, 0);
  EXPECT_EQ(absent.output, "raves-calib: error: " + mcap.string() + ": has no topic /x (topics: /camera/camera_info, "
                           "/camera/compressed, /camera/image, /lidar/points, /livox/lidar, /rosout)\n");
  std::string bytes;
  {
    std::ifstream in(mcap, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir / "cut.mcap", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const auto cut = test::runCli("info " + (dir / "cut.mcap").string());
  EXPECT_NE(cut.exit_code, 0);
  EXPECT_EQ(cut.output.rfind("raves-calib: error: " + (dir / "cut.mcap").string() + ": ", 0), 0u) << cut.output;
  EXPECT_EQ(std::count(cut.output.begin(), cut.output.end(), '\n'), 1) << cut.output;
}

TEST(ExtractCli, CalibrateFromABagListsTopicsWhenItCannotChoose) {
  const auto dir = test::scratchDir();
  const auto bag = test::writeSample(Format::Ros1Lz4, dir);
  const auto run = test::runCli("calibrate --bag " + bag.string() + " --image-topic /camera/image --out " + (dir / "o").string());
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(run.output, "raves-calib: error: " + bag.string() + ": has several lidar topics (/lidar/points, "
                        "/livox/lidar); choose one with --lidar-topic\n");
  const auto both = test::runCli("calibrate --bag " + bag.string() + " --image " + bag.string() + " --out o");
  EXPECT_NE(both.exit_code, 0) << "--bag excludes --image";
  const auto neither = test::runCli("calibrate --out " + (dir / "o").string());
  EXPECT_NE(neither.exit_code, 0);
  EXPECT_TRUE(test::contains(neither.output, "give --cloud, --image and --camera, or --bag")) << neither.output;
}

TEST(CalibrationInput, ChoosesTopicsReadsWindowAndFindsNearestImage) {
  const auto dir = test::scratchDir();
  const auto bag = openBag(test::writeSample(Format::Ros2Sqlite, dir));
  // Two lidar kinds (PointCloud2 and Livox) and two image topics: the choice must be given.
  const std::string ambiguous = [&] {
    try {
      chooseTopics(*bag, {}, true);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_TRUE(test::contains(ambiguous, "has several lidar topics (/lidar/points, /livox/lidar); choose one with --lidar-topic"))
      << ambiguous;
  EXPECT_THROW(chooseTopics(*bag, {"/camera/image", "/camera/image", ""}, true), InputError);  // not a lidar type

  const BagTopics given{"/lidar/points", "/camera/image", ""};
  const BagCalibrationInput one = loadCalibrationInput(*bag, given, {0.15, std::nullopt}, true);
  EXPECT_EQ(one.topics.camera_info, "/camera/camera_info");
  EXPECT_EQ(one.sweeps.size(), 1u);
  EXPECT_EQ(one.lidar_stamp_ns, test::cloudStamp(2));  // the first cloud at or after +0.15 s
  EXPECT_EQ(one.image_stamp_ns, test::imageStamp(1));  // images at +0.02, +0.16, +0.30 s: +0.16 is nearest +0.2
  EXPECT_NEAR(one.time_offset_s(), -0.040005, 1e-9);
  EXPECT_EQ(one.image.at(1, 0), 11);
  EXPECT_EQ(one.camera->width(), 640);

  const BagCalibrationInput all = loadCalibrationInput(*bag, given, {0.0, 1.0}, false);
  ASSERT_EQ(all.sweeps.size(), std::size_t(test::kClouds));
  for (const PointCloud& sweep : all.sweeps) EXPECT_EQ(sweep.size(), std::size_t(test::kCloudPoints - 1));
  EXPECT_EQ(all.sweep_stamps_ns[1], test::cloudStamp(1));
  // The image nearest the middle cloud (+0.2 s) is the one at +0.16 s, and the cloud nearest that is the middle one.
  EXPECT_EQ(all.image_stamp_ns, test::imageStamp(1));
  EXPECT_EQ(all.image_sweep, 2u);
  EXPECT_EQ(all.lidar_stamp_ns, test::cloudStamp(2));
  EXPECT_EQ(all.camera, nullptr);
}

}  // namespace
