#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io_test_helpers.hpp"
#include "raves/core/transform.hpp"
#include "raves/io/calibration_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "test_support.hpp"

using namespace raves;
using raves::test::expectInputError;
using raves::test::writeText;

namespace {
Eigen::Isometry3d sampleTransform() {
  return fromTranslationQuaternion(Eigen::Vector3d(0.1, -0.25, 0.5),
                                   Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, -2, 0.5).normalized())));
}
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST(ExtrinsicIo, MinimalJsonRoundTripAndForms) {
  const auto dir = test::scratchDir();
  const Eigen::Isometry3d T = sampleTransform();
  writeExtrinsicJson(dir / "gt.json", T);
  EXPECT_LT((readExtrinsic(dir / "gt.json").matrix() - T.matrix()).norm(), 1e-15);

  // translation + quaternion, JSON and YAML; a 90-degree yaw exactly.
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (const auto& [name, text] :
       {std::pair<std::string, std::string>{"tq.json", R"({"translation": [1, 2, 3], "quaternion": {"x": 0, "y": 0, "z": 0.7071067811865476, "w": 0.7071067811865476}})"},
        {"tq.yaml", "translation: [1, 2, 3]\nquaternion: {x: 0, y: 0, z: 0.7071067811865476, w: 0.7071067811865476}\n"}}) {
    const Eigen::Isometry3d E = readExtrinsic(writeText(dir / name, text));
    EXPECT_LT((E.linear() - Rz).norm(), 1e-12) << name;
    EXPECT_EQ(E.translation(), Eigen::Vector3d(1, 2, 3)) << name;
  }
  // OpenCalib calib.txt: T is the 3x4 LiDAR-to-camera block.
  const Eigen::Isometry3d O = readExtrinsic(writeText(dir / "calib.txt", "K: 1000 0 500 0 1000 400 0 0 1\nD: 0 0 0 0\n"
                                                                        "T: 0 -1 0 0.5 0 0 -1 0.25 1 0 0 -1\n"));
  Eigen::Matrix4d expected;
  expected << 0, -1, 0, 0.5, 0, 0, -1, 0.25, 1, 0, 0, -1, 0, 0, 0, 1;
  EXPECT_LT((O.matrix() - expected).norm(), 1e-12);
}

TEST(ExtrinsicIo, BadFilesAreInputErrors) {
  const auto dir = test::scratchDir();
  expectInputError([&] { readExtrinsic(dir / "none.json"); }, "no such file");
  // A 3x4 block is accepted.
  EXPECT_EQ(readExtrinsic(writeText(dir / "a.json", R"({"T_camera_lidar": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]})")).matrix(),
            Eigen::Matrix4d::Identity());
  expectInputError([&] { readExtrinsic(writeText(dir / "b.json", R"({"T_camera_lidar": [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})")); },
                   "not a rotation");
  expectInputError([&] { readExtrinsic(writeText(dir / "c.json", R"({"T_camera_lidar": [1, 2, 3]})")); }, "4x4");
  expectInputError([&] { readExtrinsic(writeText(dir / "d.json", R"({"translation": [1, 2, 3], "quaternion": {"x": 0, "y": 0, "z": 0, "w": 2}})")); },
                   "unit length");
  expectInputError([&] { readExtrinsic(writeText(dir / "e.yaml", "hello: world\n")); }, "no T_camera_lidar");
  expectInputError([&] { readExtrinsic(writeText(dir / "f.yaml", "a: [1, 2\n")); }, "invalid YAML");
  expectInputError([&] { readExtrinsic(writeText(dir / "g.json", "{\"T_camera_lidar\": ")); }, "invalid JSON");
  expectInputError([&] { readExtrinsic(writeText(dir / "k.txt", "P2: 1 0 0 0 0 1 0 0 0 0 1 0\nTr_velo_to_cam: 1 0 0\n")); },
                   "'Tr_velo_to_cam' has 3 values, expected 12");
}

TEST(CalibrationIo, JsonAndYamlRoundTripWithSchema) {
  const auto dir = test::scratchDir();
  CalibrationResult r;
  r.T_camera_lidar = sampleTransform();
  r.ok = true;
  Matrix6d cov = Matrix6d::Identity() * 1e-6;
  cov(0, 3) = cov(3, 0) = 2e-7;
  r.covariance = cov;
  r.warnings = {"rotation about z is weakly observed"};
  r.feature_counts = {{"edges", 1234}};
  r.stage_seconds = {{"refine", 0.5}};
  r.statistics = {{"score", 0.875}, {"nan_stat", std::numeric_limits<double>::quiet_NaN()}};
  writeCalibrationJson(dir / "calibration.json", r);
  writeCalibrationYaml(dir / "calibration.yaml", r);
  for (const char* name : {"calibration.json", "calibration.yaml"}) {
    const CalibrationResult back = readCalibration(dir / name);
    EXPECT_LT((back.T_camera_lidar.matrix() - r.T_camera_lidar.matrix()).norm(), 1e-14) << name;
    EXPECT_TRUE(back.ok);
    ASSERT_TRUE(back.covariance);
    EXPECT_EQ(*back.covariance, cov);
    EXPECT_EQ(back.warnings, r.warnings);
    EXPECT_EQ(back.feature_counts, r.feature_counts);
    EXPECT_EQ(back.stage_seconds, r.stage_seconds);
    EXPECT_EQ(back.statistics.at("score"), 0.875);
    EXPECT_TRUE(std::isnan(back.statistics.at("nan_stat")));
    // readExtrinsic takes the calibration file too.
    EXPECT_LT((readExtrinsic(dir / name).matrix() - r.T_camera_lidar.matrix()).norm(), 1e-14) << name;
  }
  // The schema's derived entries, checked on the JSON.
  const auto j = nlohmann::json::parse(slurp(dir / "calibration.json"));
  EXPECT_EQ(j["status"], "ok");
  const Eigen::Vector4d q = quaternionXYZW(r.T_camera_lidar.linear());
  EXPECT_NEAR(j["quaternion"]["w"].get<double>(), q[3], 1e-15);
  EXPECT_NEAR(j["T_lidar_camera"][0][3].get<double>(), r.T_camera_lidar.inverse().translation().x(), 1e-15);
  EXPECT_NEAR(j["uncertainty"]["std_rotation_deg"][0].get<double>(), 1e-3 * kRadToDeg, 1e-12);
  const std::string ros = j["ros_static_transform"]["camera_to_lidar"];
  std::istringstream ss(ros);
  double v[7];
  for (double& x : v) ss >> x;
  std::string parent, child;
  ss >> parent >> child;
  EXPECT_EQ(parent, "camera");
  EXPECT_EQ(child, "lidar");
  EXPECT_NEAR(v[0], 0.1, 1e-9);
  EXPECT_NEAR(v[6], q[3], 1e-8);
  const std::string back_ros = j["ros_static_transform"]["lidar_to_camera"];
  EXPECT_NE(back_ros.find("lidar camera"), std::string::npos);
  EXPECT_NEAR(j["camera_in_lidar"]["roll_pitch_yaw_deg"][2].get<double>(),
              rollPitchYaw(r.T_camera_lidar.inverse().linear())[2] * kRadToDeg, 1e-12);

  CalibrationResult failed;
  failed.failure_reason = "too few edges";
  writeCalibrationYaml(dir / "failed.yaml", failed);
  const CalibrationResult f = readCalibration(dir / "failed.yaml");
  EXPECT_FALSE(f.ok);
  EXPECT_EQ(f.failure_reason, "too few edges");
  EXPECT_FALSE(f.covariance);
  expectInputError([&] { readCalibration(writeText(dir / "x.json", R"({"T_camera_lidar": [1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]})")); },
                   "status");
}
