// End to end: raves-calib info on files the writers made, and its one-line errors.
#include <gtest/gtest.h>

#include <algorithm>

#include "io_test_helpers.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "raves/sim/simulation.hpp"
#include "test_support.hpp"

using namespace raves;

namespace {
using test::CliRun;
using test::runCli;
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(CliInfo, DescribesCloudsCamerasAndExtrinsics) {
  const auto dir = test::scratchDir();
  PointCloud cloud;
  cloud.points = {{10, 0, 0}, {0, 10, 1}, {-10, 0, -1}, {0, -20, 0}};
  cloud.intensity = {0.1f, 0.2f, 0.5f, 1.0f};
  writePcd(dir / "c.pcd", cloud, PcdEncoding::BinaryCompressed);
  writeCameraInfoYaml(dir / "cam.yaml", PinholeCamera(640, 480, 500, 500, 320, 240));
  writeExtrinsicJson(dir / "gt.json", Eigen::Isometry3d(Eigen::Translation3d(1, 2, 3)));
  const CliRun run = runCli("info " + (dir / "c.pcd").string() + " " + (dir / "cam.yaml").string() + " " +
                         (dir / "gt.json").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "format: pcd binary_compressed")) << run.output;
  EXPECT_TRUE(contains(run.output, "points: 4 (of 4 in the file; 0 non-finite dropped)")) << run.output;
  EXPECT_TRUE(contains(run.output, "range: min 10.000  median 10.050  max 20.000 m")) << run.output;
  EXPECT_TRUE(contains(run.output, "looks normalised to 0..1")) << run.output;
  EXPECT_TRUE(contains(run.output, "camera: pinhole, 640x480")) << run.output;
  EXPECT_TRUE(contains(run.output, "translation 1.000000 2.000000 3.000000 m")) << run.output;

  const std::vector<float> raw = {1, 2, 3, 4, 5, 6};
  test::writeText(dir / "r.bin", std::string(reinterpret_cast<const char*>(raw.data()), 24));
  const CliRun bin = runCli("info --bin-fields x,y,z " + (dir / "r.bin").string());
  EXPECT_EQ(bin.exit_code, 0) << bin.output;
  EXPECT_TRUE(contains(bin.output, "points: 2")) << bin.output;
}

TEST(CliInfo, ErrorsAreOneLineAndNonZero) {
  const auto dir = test::scratchDir();
  const CliRun missing = runCli("info " + (dir / "none.pcd").string());
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_EQ(missing.output, "raves-calib: error: " + (dir / "none.pcd").string() + ": no such file\n");
  const std::vector<float> raw = {1, 2, 3, 4, 5};
  test::writeText(dir / "odd.bin", std::string(reinterpret_cast<const char*>(raw.data()), 20));
  const CliRun odd = runCli("info " + (dir / "odd.bin").string());
  EXPECT_NE(odd.exit_code, 0);
  EXPECT_TRUE(contains(odd.output, "not a multiple")) << odd.output;
  EXPECT_EQ(std::count(odd.output.begin(), odd.output.end(), '\n'), 1);
  const CliRun fields = runCli("info --bin-fields x,y,q " + (dir / "odd.bin").string());
  EXPECT_NE(fields.exit_code, 0);
  EXPECT_TRUE(contains(fields.output, "--bin-fields: unknown field 'q'")) << fields.output;
}

TEST(CliInfo, SaysWhereASpinningLidarSitsWhenNotAtTheOrigin) {
  const auto dir = test::scratchDir();
  sim::SimulationOptions o;
  o.seed = 3;
  o.lidar = sim::LidarKind::Vlp16;
  PointCloud sweep = sim::simulate(o).clouds.front();
  writePcd(dir / "sensor.pcd", sweep);
  translate(sweep, Eigen::Vector3d(1.2, -0.4, 1.8));
  writePcd(dir / "vehicle.pcd", sweep);
  const CliRun at_sensor = runCli("info " + (dir / "sensor.pcd").string());
  EXPECT_FALSE(contains(at_sensor.output, "spinning LiDAR at")) << at_sensor.output;
  const CliRun in_vehicle = runCli("info " + (dir / "vehicle.pcd").string());
  EXPECT_TRUE(contains(in_vehicle.output, "spinning LiDAR at [1.20 -0.40 1.80] m, not at the origin"))
      << in_vehicle.output;
}
