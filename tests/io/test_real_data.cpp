// The real files in ../shared/data: every cloud loads with its true point count, and the native
// calibration files give cases.json's ground truth.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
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

namespace {
Eigen::Matrix4d caseMatrix(const nlohmann::json& c) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) M(r, k) = c["T_camera_lidar"][r][k].get<double>();
  return M;
}
/// The calibration file that sits beside a case's cloud, when it has one.
std::optional<std::filesystem::path> nativeCalib(const std::filesystem::path& dir, const nlohmann::json& c) {
  const std::filesystem::path lidar = dir / c["lidar"].get<std::string>();
  const std::string id = c["id"];
  if (id.rfind("kitti-train-", 0) == 0)
    return dir / "kitti/training/calib" / (lidar.stem().string() + ".txt");
  if (id.rfind("kitti-cropped-", 0) == 0) return lidar.parent_path() / (lidar.stem().string() + "_calib.txt");
  if (id.rfind("opencalib-", 0) == 0) return lidar.parent_path() / "calib.txt";
  return std::nullopt;
}
}  // namespace

TEST(RealData, NativeCalibrationFilesGiveTheGroundTruth) {
  RAVES_REQUIRE_SHARED_DATA(dir);
  int checked = 0;
  for (const auto& c : loadCases(dir)) {
    const auto calib = nativeCalib(dir, c);
    if (!calib) continue;
    const Eigen::Matrix4d T = readExtrinsic(*calib).matrix();
    EXPECT_LT((T - caseMatrix(c)).cwiseAbs().maxCoeff(), 1e-6) << c["id"] << "\n" << T;
    // The intrinsics too: K from P2 (KITTI) or K and D (OpenCalib), with the size from cases.json.
    const auto& cam = c["camera"];
    const ImageSize size{cam["width"].get<int>(), cam["height"].get<int>()};
    const auto camera = readCamera(*calib, size);
    const auto* pinhole = dynamic_cast<const PinholeCamera*>(camera.get());
    ASSERT_NE(pinhole, nullptr);
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(pinhole->K()(r, k), cam["K"][r][k].get<double>(), 1e-9) << c["id"];
    const auto& D = pinhole->distortion();
    for (std::size_t i = 0; i < D.size(); ++i) EXPECT_NEAR(D[i], cam["D"][i].get<double>(), 1e-12) << c["id"];
    ++checked;
  }
  EXPECT_EQ(checked, 11);
}

TEST(RealData, KittiCompositionByHand) {
  RAVES_REQUIRE_SHARED_DATA(dir);
  // 000001's calib/000001.txt, composed here independently: T = [I b; 0 1] * R0_rect * Tr_velo_to_cam.
  std::ifstream in(dir / "kitti/training/calib/000001.txt");
  std::map<std::string, std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    for (double v; ss >> v;) rows[key].push_back(v);
  }
  const Eigen::Matrix<double, 3, 4, Eigen::RowMajor> P2(rows["P2:"].data());
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R0(rows["R0_rect:"].data());
  const Eigen::Matrix<double, 3, 4, Eigen::RowMajor> Tr(rows["Tr_velo_to_cam:"].data());
  Eigen::Matrix4d B = Eigen::Matrix4d::Identity(), R = B, V = B;
  B.topRightCorner<3, 1>() = P2.leftCols<3>().inverse() * P2.col(3);
  R.topLeftCorner<3, 3>() = R0;
  V.topRows<3>() = Tr;
  const Eigen::Matrix4d expected = B * R * V;
  const Eigen::Matrix4d T = readExtrinsic(dir / "kitti/training/calib/000001.txt").matrix();
  EXPECT_LT((T - expected).cwiseAbs().maxCoeff(), 1e-6) << T << "\n\n" << expected;
  for (const auto& c : loadCases(dir)) {
    if (c["id"] == "kitti-train-000001") {
      EXPECT_LT((expected - caseMatrix(c)).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST(RealData, CasesJsonCamerasParse) {
  RAVES_REQUIRE_SHARED_DATA(dir);
  for (const auto& c : loadCases(dir)) {
    const auto camera = cameraFromJsonText(c["camera"].dump(), c["id"]);
    EXPECT_EQ(camera->name(), "pinhole");
    EXPECT_EQ(camera->width(), c["camera"]["width"].get<int>());
    EXPECT_EQ(camera->height(), c["camera"]["height"].get<int>());
  }
}
