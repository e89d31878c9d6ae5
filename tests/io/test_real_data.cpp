// The real files in ../shared/data: every cloud loads with its true point count, and the native
// calibration files give cases.json's ground truth.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "raves/io/camera_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "test_support.hpp"

using namespace raves;

namespace {
nlohmann::json loadCases(const std::filesystem::path& dir) {
  std::ifstream in(dir / "cases.json");
  return nlohmann::json::parse(in)["cases"];
}
}  // namespace

TEST(RealData, EveryCaseCloudLoads) {
  RAVES_REQUIRE_SHARED_DATA(dir);
  for (const auto& c : loadCases(dir)) {
    const auto path = dir / c["lidar"].get<std::string>();
    CloudReadReport report;
    const PointCloud cloud = readPointCloud(path, {}, &report);
    EXPECT_GT(cloud.size(), 1000u) << c["id"];
    EXPECT_EQ(cloud.size() + report.dropped_non_finite, report.points_in_file) << c["id"];
    EXPECT_TRUE(cloud.hasIntensity()) << c["id"];
    const std::string format = c["lidar_format"];
    if (format == "kitti_bin") {
      EXPECT_EQ(report.points_in_file * 16, std::filesystem::file_size(path)) << c["id"];
    }
    if (format == "nuscenes_bin") {
      EXPECT_EQ(report.points_in_file * 20, std::filesystem::file_size(path));
      EXPECT_TRUE(cloud.hasRing());
    }
    if (format == "pcd") {
      // The header's own POINTS line, read independently of the reader under test.
      std::ifstream in(path, std::ios::binary);
      std::string line;
      std::size_t declared = 0;
      while (std::getline(in, line) && line.rfind("DATA", 0) != 0)
        if (line.rfind("POINTS ", 0) == 0) declared = std::stoul(line.substr(7));
      EXPECT_EQ(report.points_in_file, declared) << c["id"];
    }
  }
}
