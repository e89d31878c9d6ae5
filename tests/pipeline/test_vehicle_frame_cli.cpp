// `calibrate` on scans of a static spinning LiDAR stored in a vehicle's frame: the LiDAR is found from the first
// scan (the merged cloud no longer shows it), the scans are merged as seen from it, and the result comes back in
// the vehicle frame (measured: 0.108 deg / 2.5 cm; 0.109 deg / 2.4 cm for the same scans left in the LiDAR's frame).
#include <gtest/gtest.h>

#include <filesystem>

#include "raves/core/transform.hpp"
#include "raves/io/calibration_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "test_support.hpp"

namespace raves {
namespace {

namespace fs = std::filesystem;

TEST(VehicleFrameCli, MergedScansAreCalibratedFromTheirLidar) {
  const auto dir = test::scratchDir();
  const auto sim = test::runCli("--quiet simulate --scene outdoor --lidar hdl64 --seed 7103 --random-extrinsic "
                                "--frames 2 --motion static --out " + (dir / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  Eigen::Isometry3d lidar_in_vehicle = Eigen::Isometry3d::Identity();
  lidar_in_vehicle.translation() = Eigen::Vector3d(1.2, -0.4, 1.8);
  std::string clouds;
  for (const char* scan : {"cloud_000.pcd", "cloud_001.pcd"}) {
    PointCloud cloud = readPointCloud(dir / "sim" / scan);
    translate(cloud, lidar_in_vehicle.translation());
    writePcd(dir / scan, cloud);
    clouds += " --cloud " + (dir / scan).string();
  }
  const Eigen::Isometry3d truth = readExtrinsic(dir / "sim" / "ground_truth.json") * lidar_in_vehicle.inverse();
  Eigen::Isometry3d guess = truth;
  guess.linear() = expSO3(Eigen::Vector3d(1, -1, 0.5).normalized() * 2.0 * kDegToRad) * truth.rotation();
  writeExtrinsicJson(dir / "guess.json", guess);

  const auto run = test::runCli("--quiet calibrate" + clouds + " --image " + (dir / "sim" / "image.png").string() +
                                " --camera " + (dir / "sim" / "camera.yaml").string() + " --initial " +
                                (dir / "guess.json").string() + " --out " + (dir / "out").string());
  const CalibrationResult r = readCalibration(dir / "out" / "calibration.json");
  const double rotation_deg = rotationAngleDeg(r.T_camera_lidar.rotation() * truth.rotation().transpose());
  const double centre_m = (r.T_camera_lidar.inverse().translation() - truth.inverse().translation()).norm();
  std::printf("merged scans in a vehicle frame: %.3f deg, %.1f cm (%s)\n", rotation_deg, 100 * centre_m,
              r.ok ? "ok" : r.failure_reason.c_str());
  EXPECT_LT(rotation_deg, 0.5);
  EXPECT_LT(centre_m, 0.05);
  EXPECT_NEAR(r.statistics.at("lidar_origin_x_m"), 1.2, 0.01);
  EXPECT_NEAR(r.statistics.at("lidar_origin_y_m"), -0.4, 0.01);
  EXPECT_NEAR(r.statistics.at("lidar_origin_z_m"), 1.8, 0.01);
}

}  // namespace
}  // namespace raves
