// Several scenes of one rig against one: per simulated rig (a random mounting of a dense Livox-like LiDAR and the
// pinhole camera), three scenes (outdoor, indoor, semi-structured in turn) simulated with the same extrinsic;
// `calibrate` on the first scene alone and with `--pair` on all three, errors against the ground truth. Then,
// when ../shared/data is present, the real KITTI drive: frame 10 alone against `--pair` over five frames.
// Usage: accuracy_multi_scene [--rigs N] [--first-seed S] [--guess DEG METRES] [--no-real] [--real-only] [--work DIR]
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "raves/core/transform.hpp"
#include "raves/io/calibration_io.hpp"
#include "raves/io/extrinsic_io.hpp"

namespace fs = std::filesystem;
using raves::bench::runChild;

namespace {

struct View {
  std::string cloud, image;
};

struct Outcome {
  bool ran = false, reported_ok = false;
  double rotation_deg = -1, translation_m = -1, seconds = 0;
  bool success() const { return ran && rotation_deg < 1.0 && translation_m < 0.10; }
};

struct Guess {
  double degrees = 0.0, metres = 0.0;
};

// The ground truth turned and moved by the guess's offsets in directions drawn from `seed`, as a file.
std::string writeGuess(const Eigen::Isometry3d& truth, const Guess& guess, unsigned seed, const fs::path& dir) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n;
  Eigen::Isometry3d T = truth;
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  const Eigen::Vector3d shift = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  T.linear() = raves::expSO3(axis * guess.degrees * raves::kDegToRad) * T.rotation();
  T.translation() += guess.metres * shift;
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({T.matrix()(r, 0), T.matrix()(r, 1), T.matrix()(r, 2), T.matrix()(r, 3)});
  const fs::path path = dir / "initial.json";
  std::ofstream(path) << nlohmann::json{{"T_camera_lidar", rows}}.dump();
  return path.string();
}

Outcome calibrateViews(const std::vector<View>& views, const std::string& camera, const Eigen::Isometry3d& truth,
                       const std::vector<std::string>& extra, const fs::path& out) {
  std::vector<std::string> args{raves::bench::cliPath(), "--quiet", "calibrate", "--camera", camera,
                                "--out", out.string()};
  if (views.size() == 1) {
    args.insert(args.end(), {"--cloud", views[0].cloud, "--image", views[0].image});
  } else {
    for (const View& v : views) args.insert(args.end(), {"--pair", v.cloud + "," + v.image});
  }
  args.insert(args.end(), extra.begin(), extra.end());
  fs::create_directories(out);
  const auto run = runChild(args, (out / "calibrate.log").string());
  Outcome o;
  o.seconds = run.seconds;
  if (!fs::exists(out / "calibration.json")) return o;
  const raves::CalibrationResult r = raves::readCalibration(out / "calibration.json");
  o.ran = true;
  o.reported_ok = r.ok;
  o.rotation_deg = raves::rotationAngleDeg(r.T_camera_lidar.rotation() * truth.rotation().transpose());
  o.translation_m = (r.T_camera_lidar.translation() - truth.translation()).norm();
  return o;
}

const char* verdict(const Outcome& o) {
  if (!o.ran) return "no result";
  if (o.success()) return o.reported_ok ? "ok" : "ok (reported failed)";
  return o.reported_ok ? "WRONG (reported ok)" : "failed (reported)";
}

void printRow(const std::string& name, const Outcome& o) {
  std::printf("%-34s %9.3f %9.2f %7.1f  %s\n", name.c_str(), o.rotation_deg, 100 * o.translation_m, o.seconds,
              verdict(o));
  std::fflush(stdout);
}

void summarise(const char* label, const std::vector<Outcome>& rows) {
  if (rows.empty()) return;
  std::vector<double> rot, trans;
  int success = 0, reported = 0, wrong = 0;
  for (const auto& o : rows) {
    success += o.success();
    reported += o.reported_ok;
    wrong += o.reported_ok && !o.success();
    if (o.ran) rot.push_back(o.rotation_deg), trans.push_back(o.translation_m);
  }
  std::sort(rot.begin(), rot.end());
  std::sort(trans.begin(), trans.end());
  auto median = [](const std::vector<double>& v) { return v.empty() ? -1.0 : v[v.size() / 2]; };
  auto worst = [](const std::vector<double>& v) { return v.empty() ? -1.0 : v.back(); };
  std::printf("%s: success %d/%zu (< 1 deg and < 10 cm); rotation median %.3f worst %.3f deg; translation median "
              "%.2f worst %.2f cm; reported ok %d, of them wrong %d\n",
              label, success, rows.size(), median(rot), worst(rot), 100 * median(trans), 100 * worst(trans), reported,
              wrong);
}

void simulatedRigs(int rigs, int first_seed, const Guess& guess, const fs::path& work) {
  const char* scenes[] = {"outdoor", "indoor", "semi-structured"};
  std::vector<Outcome> one, three;
  std::printf("%-34s %9s %9s %7s\n", "case", "rot_deg", "trans_cm", "s");
  for (int rig = 0; rig < rigs; ++rig) {
    const int seed = first_seed + rig;
    const fs::path dir = work / ("rig" + std::to_string(seed));
    std::vector<View> views;
    std::string first_scene;
    for (int k = 0; k < 3; ++k) {
      const fs::path scene = dir / ("scene" + std::to_string(k));
      const std::string kind = scenes[(rig + k) % 3];
      if (k == 0) first_scene = kind;
      std::vector<std::string> sim{raves::bench::cliPath(), "--quiet", "simulate", "--scene", kind, "--lidar",
                                   "livox-avia", "--integration", "1", "--seed", std::to_string(seed + 1000 * k),
                                   "--out", scene.string()};
      if (k == 0) sim.push_back("--random-extrinsic");
      else sim.insert(sim.end(), {"--extrinsic", (dir / "scene0" / "ground_truth.json").string()});
      if (runChild(sim, (dir / "simulate.log").string()).exit_code != 0) break;
      views.push_back({(scene / "cloud.pcd").string(), (scene / "image.png").string()});
    }
    if (views.size() != 3) {
      std::printf("rig %d: simulation failed\n", seed);
      continue;
    }
    const Eigen::Isometry3d truth = raves::readExtrinsic(dir / "scene0" / "ground_truth.json");
    std::vector<std::string> extra;
    if (guess.degrees > 0 || guess.metres > 0) extra = {"--initial", writeGuess(truth, guess, unsigned(seed), dir)};
    const std::string camera = (dir / "scene0" / "camera.yaml").string();
    one.push_back(calibrateViews({views[0]}, camera, truth, extra, dir / "one"));
    printRow("rig " + std::to_string(seed) + " " + first_scene + " alone", one.back());
    three.push_back(calibrateViews(views, camera, truth, extra, dir / "three"));
    printRow("rig " + std::to_string(seed) + " three scenes", three.back());
  }
  summarise("1 scene ", one);
  summarise("3 scenes", three);
}

// The KITTI drive: frame 10 alone, and frames 0, 5, 10, 15, 19 as pairs.
void kittiDrive(const fs::path& data, const fs::path& work) {
  const auto cases = nlohmann::json::parse(std::ifstream(data / "cases.json"));
  for (const auto& entry : cases["cases"]) {
    if (entry["id"] != "kitti-raw-0926-sequence") continue;
    fs::create_directories(work);
    std::ofstream(work / "camera.json") << entry["camera"].dump();
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m(r, k) = entry["T_camera_lidar"][r][k];
    const Eigen::Isometry3d truth = raves::fromMatrix(m);
    const auto& lidar = entry["sequence"]["lidar"];
    const auto& images = entry["sequence"]["images"];
    auto view = [&](std::size_t i) {
      return View{(data / lidar[i].get<std::string>()).string(), (data / images[i].get<std::string>()).string()};
    };
    const std::string camera = (work / "camera.json").string();
    printRow("kitti drive frame 10 alone", calibrateViews({view(10)}, camera, truth, {}, work / "frame10"));
    std::vector<View> five;
    for (const std::size_t i : {0, 5, 10, 15, 19}) five.push_back(view(i));
    printRow("kitti drive 5 frames (--pair)", calibrateViews(five, camera, truth, {}, work / "five"));
  }
}

}  // namespace

int main(int argc, char** argv) {
  int rigs = 10, first_seed = 9100;
  Guess guess;
  bool real = true, simulated = true;
  fs::path work = fs::temp_directory_path() / ("raves-multi-scene-" + std::to_string(::getpid()));
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--rigs") && i + 1 < argc) rigs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--first-seed") && i + 1 < argc) first_seed = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--guess") && i + 2 < argc) {
      guess.degrees = std::atof(argv[++i]);
      guess.metres = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--no-real")) real = false;
    else if (!std::strcmp(argv[i], "--real-only")) simulated = false;
    else if (!std::strcmp(argv[i], "--work") && i + 1 < argc) work = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--rigs N] [--first-seed S] [--guess DEG METRES] [--no-real] [--real-only] "
                           "[--work DIR]\n", argv[0]);
      return 2;
    }
  }
  if (simulated) simulatedRigs(rigs, first_seed, guess, work);
  const fs::path data = RAVES_SHARED_DATA_DIR;
  if (real && fs::exists(data / "cases.json")) kittiDrive(data, work / "kitti");
  return 0;
}
