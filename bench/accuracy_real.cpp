// Accuracy on the real pairs in ../shared/data: calibrates every non-cropped case with no initial guess and
// with the ground truth rotated 10 degrees about a random axis, and prints a table of errors and times.
// Usage: accuracy_real [DATA_DIR] [--only ID_SUBSTRING]
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>

#include "raves/calib/calibrate.hpp"
#include "raves/core/opencv_bridge.hpp"
#include "raves/io/point_cloud_io.hpp"

using namespace raves;

namespace {

Eigen::Matrix4d matrixFromJson(const nlohmann::json& j) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = j[r][c];
  return M;
}

std::unique_ptr<CameraModel> cameraFromCase(const nlohmann::json& c) {
  const auto& K = c["K"];
  std::vector<double> D = c["D"].get<std::vector<double>>();
  return std::make_unique<PinholeCamera>(c["width"], c["height"], K[0][0], K[1][1], K[0][2], K[1][2], D);
}

struct Errors {
  double rotation_deg, translation_m;
};

Errors errorsOf(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  return {rotationAngleDeg(estimate.rotation() * truth.rotation().transpose()),
          (estimate.translation() - truth.translation()).norm()};
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = argc > 1 ? argv[1] : RAVES_SHARED_DATA_DIR;
  std::string only = argc > 3 ? argv[3] : "";
  std::ifstream in(dir + "/cases.json");
  if (!in) {
    std::printf("no data at %s: nothing to measure\n", dir.c_str());
    return 0;
  }
  const auto cases = nlohmann::json::parse(in)["cases"];
  std::mt19937 rng(42);
  std::printf("%-28s %-8s %9s %9s %7s %s\n", "case", "mode", "rot_deg", "trans_cm", "time_s", "status");
  for (const auto& c : cases) {
    const std::string id = c["id"];
    if (c.value("cropped_with_ground_truth", false) || (!only.empty() && id.find(only) == std::string::npos)) continue;
    CloudReadOptions read;
    if (c["lidar_format"] == "nuscenes_bin") read.bin_fields = {"x", "y", "z", "intensity", "ring"};
    const PointCloud cloud = readPointCloud(dir + "/" + std::string(c["lidar"]), read);
    const cv::Mat mat = cv::imread(dir + "/" + std::string(c["image"]), cv::IMREAD_COLOR);
    const ImageU8 image = fromMat<std::uint8_t>(mat);
    const auto camera = cameraFromCase(c["camera"]);
    const Eigen::Isometry3d truth = fromMatrix(matrixFromJson(c["T_camera_lidar"]));
    for (const bool with_initial : {false, true}) {
      CalibrationOptions options;
      if (with_initial) {
        std::normal_distribution<double> n;
        const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
        Eigen::Isometry3d guess = truth;
        guess.linear() = expSO3(axis * 10 * kDegToRad) * truth.rotation();
        guess.translation().setZero();
        options.initial = guess;
      }
      const auto start = std::chrono::steady_clock::now();
      const CalibrationResult r = calibrate(cloud, image, *camera, options);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const Errors e = errorsOf(r.T_camera_lidar, truth);
      std::printf("%-28s %-8s %9.3f %9.1f %7.1f %s\n", id.c_str(), with_initial ? "init10" : "noguess", e.rotation_deg,
                  100 * e.translation_m, seconds, r.ok ? "ok" : ("failed: " + r.failure_reason).c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
