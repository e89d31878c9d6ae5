// Accuracy of `raves-calib calibrate` with no initial guess, run as the user runs it: on the simulated cases of a
// case file (simulated with `raves-calib simulate`) and on every non-cropped pair in ../shared/data when present.
// Per case: rotation and translation error against the ground truth and the checkerboard NRE where a board is
// in view (both by `raves-calib evaluate`), wall time and peak memory of calibrate; then a summary.
// Usage: accuracy [--cases FILE] [--data DIR] [--short] [--no-real] [--ablation] [--guess DEG METRES]
//                 [--guess-no-translation DEG] [--trust DEG METRES] [--image-sweep] [--vehicle-frame X Y Z]
//                 [--work DIR]
//   --short     the first 2 simulated cases and the first real pair (for CI)
//   --ablation  every case twice, with and without the feature-distribution weights (the paper's ablation)
//   --guess     calibrate from an initial guess: the ground truth turned DEG about a random axis and moved METRES
//   --guess-no-translation  the ground truth turned DEG about a random axis, with its translation set to zero
//   --trust     with a guess: calibrate's --initial-trust (how far the guess may be off)
//   --image-sweep  sequences (frames=N in the case file) are calibrated on the sweep taken with the image alone,
//                  not on their local map
//   --vehicle-frame  every cloud moved into a frame in which the LiDAR sits at (X, Y, Z) metres, as recordings in
//                  a vehicle's frame hold them (written as PCD beside the run), its ground truth with it
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "real_pairs.hpp"
#include "raves/core/transform.hpp"
#include "raves/io/point_cloud_io.hpp"

namespace fs = std::filesystem;
using raves::bench::ChildRun;
using raves::bench::runChild;

namespace {

struct Case {
  std::string name;
  std::vector<std::string> clouds;
  std::string image, camera, ground_truth;
  std::vector<std::string> calibrate_extra;  ///< e.g. --bin-fields
  std::vector<std::string> board;            ///< evaluate's --checkerboard/--board-size, when a board is in view
};

struct Outcome {
  std::string name;
  bool ran = false, reported_ok = false;
  double rotation_deg = -1, translation_m = -1, seconds = 0, peak_mb = 0;
  std::optional<double> nre_px;
  /// The reported standard deviation of the rotation angle and of the translation (root sum of the per-axis ones).
  std::optional<double> sd_deg, sd_m;
  bool real = false;  ///< real pairs are judged as the issue's real-data floors are: < 2 deg and < 20 cm
  bool success() const {
    return ran && rotation_deg >= 0 && rotation_deg < (real ? 2.0 : 1.0) && translation_m < (real ? 0.20 : 0.10);
  }
};

std::string token(const std::vector<std::string>& words, const std::string& key, const std::string& fallback) {
  for (const auto& w : words)
    if (w.rfind(key + "=", 0) == 0) return w.substr(key.size() + 1);
  return fallback;
}

// Simulates one case-file line into `dir`; nothing when the simulator fails.
std::optional<Case> simulatedCase(const std::string& line, const fs::path& dir, bool image_sweep_only) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.size() < 4) return std::nullopt;
  const bool board = std::count(words.begin(), words.end(), "checkerboard") > 0;
  std::vector<std::string> args{raves::bench::cliPath(), "--quiet", "simulate", "--seed", words[0], "--scene", words[1],
                                "--lidar", words[2], "--camera", words[3], "--out", dir.string(),
                                "--image-scale", token(words, "scale", "1"), "--integration", token(words, "integration", "0.1")};
  if (const std::string overlap = token(words, "overlap", ""); !overlap.empty())
    args.insert(args.end(), {"--min-overlap", overlap});
  if (board) args.push_back("--checkerboard");
  if (std::count(words.begin(), words.end(), "random-extrinsic")) args.push_back("--random-extrinsic");
  const int frames = std::stoi(token(words, "frames", "1"));
  if (frames > 1)
    args.insert(args.end(), {"--frames", std::to_string(frames), "--motion", token(words, "motion", "drive"),
                             "--movers", token(words, "movers", "0")});
  fs::create_directories(dir);
  if (runChild(args, (dir / "simulate.log").string()).exit_code != 0) return std::nullopt;
  Case c{"sim-" + words[0] + "-" + words[1] + "-" + words[2] + "-" + words[3],
         {(dir / "cloud.pcd").string()}, (dir / "image.png").string(), (dir / "camera.yaml").string(),
         (dir / "ground_truth.json").string(), {}, {}};
  if (frames > 1) {
    // A sequence: its local map, or (--image-sweep) the sweep taken with the image alone.
    auto sweep = [&](int k) {
      char name[32];
      std::snprintf(name, sizeof name, "cloud_%03d.pcd", k);
      return (dir / name).string();
    };
    c.clouds.clear();
    if (image_sweep_only) {
      c.name += "-sweep";
      c.clouds.push_back(sweep(frames / 2));
    } else {
      c.name += "-map";
      for (int k = 0; k < frames; ++k) c.clouds.push_back(sweep(k));
      c.calibrate_extra = {"--local-map"};
    }
  }
  if (board) {
    const auto manifest = nlohmann::json::parse(std::ifstream(dir / "manifest.json"))["checkerboard"];
    const int cols = manifest["inner_corners"][0], rows = manifest["inner_corners"][1];
    const double square = manifest["square_m"];
    // The simulator's boards have a margin of 0.6 squares around the pattern.
    char size[64];
    std::snprintf(size, sizeof size, "%.4fx%.4f", (cols + 2.2) * square, (rows + 2.2) * square);
    c.board = {"--checkerboard", std::to_string(cols) + "x" + std::to_string(rows) + ":" + std::to_string(square),
               "--board-size", size};
  }
  return c;
}

// Every non-cropped pair of cases.json, with its camera and ground truth written as files the CLI reads.
std::vector<Case> realCases(const fs::path& data, const fs::path& work) {
  std::vector<Case> cases;
  for (const raves::bench::RealPair& pair : raves::bench::realPairs(data)) {
    const fs::path dir = work / pair.id;
    fs::create_directories(dir);
    std::ofstream(dir / "camera.json") << pair.camera.dump();
    std::ofstream(dir / "ground_truth.json") << nlohmann::json{{"T_camera_lidar", pair.entry["T_camera_lidar"]}}.dump();
    Case c{pair.id, {pair.cloud.string()}, pair.image.string(), (dir / "camera.json").string(),
           (dir / "ground_truth.json").string(), {}, {}};
    if (pair.lidar_format == "nuscenes_bin") c.calibrate_extra = {"--bin-fields", "x,y,z,intensity,ring"};
    if (pair.entry.contains("checkerboard")) {
      const auto& b = pair.entry["checkerboard"];
      c.board = {"--checkerboard",
                 std::to_string(int(b["inner_corners"][0])) + "x" + std::to_string(int(b["inner_corners"][1])) + ":" +
                     std::to_string(double(b["square_m"])),
                 "--board-size", std::to_string(double(b["board_size_m"][0])) + "x" + std::to_string(double(b["board_size_m"][1]))};
    }
    cases.push_back(c);
  }
  return cases;
}

Eigen::Isometry3d readGroundTruth(const std::string& path) {
  const auto rows = nlohmann::json::parse(std::ifstream(path))["T_camera_lidar"];
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) m(r, k) = rows[r][k];
  return raves::fromMatrix(m);
}

std::string writeExtrinsic(const Eigen::Isometry3d& T, const fs::path& path) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) out.push_back({T.matrix()(r, 0), T.matrix()(r, 1), T.matrix()(r, 2), T.matrix()(r, 3)});
  std::ofstream(path) << nlohmann::json{{"T_camera_lidar", out}}.dump();
  return path.string();
}

struct Guess {
  double degrees = 0.0, metres = 0.0;
  bool zero_translation = false;
};

// The ground truth moved by the guess offset in a direction drawn from `seed`, written as an extrinsic file.
std::string writeGuess(const Case& c, const Guess& guess, unsigned seed, const fs::path& dir) {
  Eigen::Isometry3d T = readGroundTruth(c.ground_truth);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n;
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  const Eigen::Vector3d shift = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  T.linear() = raves::expSO3(axis * guess.degrees * raves::kDegToRad) * T.rotation();
  T.translation() += guess.metres * shift;
  if (guess.zero_translation) T.translation().setZero();
  return writeExtrinsic(T, dir / "initial.json");
}

// The case with its clouds moved so that the LiDAR sits at `lidar_position`, written into `dir`.
Case inVehicleFrame(Case c, const Eigen::Vector3d& lidar_position, const fs::path& dir) {
  raves::CloudReadOptions read;
  if (c.calibrate_extra.size() == 2 && c.calibrate_extra[0] == "--bin-fields") {
    std::stringstream fields(c.calibrate_extra[1]);
    for (std::string f; std::getline(fields, f, ',');) read.bin_fields.push_back(f);
    c.calibrate_extra.clear();
  }
  for (std::size_t k = 0; k < c.clouds.size(); ++k) {
    raves::PointCloud cloud = raves::readPointCloud(c.clouds[k], read);
    raves::translate(cloud, lidar_position);
    c.clouds[k] = (dir / ("cloud_in_vehicle_" + std::to_string(k) + ".pcd")).string();
    raves::writePcd(c.clouds[k], cloud);
  }
  Eigen::Isometry3d lidar_in_vehicle = Eigen::Isometry3d::Identity();
  lidar_in_vehicle.translation() = lidar_position;
  c.ground_truth = writeExtrinsic(readGroundTruth(c.ground_truth) * lidar_in_vehicle.inverse(),
                                  dir / "ground_truth_in_vehicle.json");
  return c;
}

// `initial`: calibrate's arguments for the guess (none without one).
Outcome runCase(const Case& c, const fs::path& dir, bool weights, const std::vector<std::string>& initial) {
  Outcome o;
  o.name = c.name + (weights ? "" : " (no weights)");
  o.real = c.name.rfind("sim-", 0) != 0;
  const fs::path out = dir / (weights ? "calibration" : "calibration_unweighted");
  std::vector<std::string> args{raves::bench::cliPath(), "--quiet", "calibrate"};
  for (const auto& cloud : c.clouds) args.insert(args.end(), {"--cloud", cloud});
  args.insert(args.end(), {"--image", c.image, "--camera", c.camera, "--out", out.string()});
  args.insert(args.end(), c.calibrate_extra.begin(), c.calibrate_extra.end());
  if (!weights) args.push_back("--no-distribution-weights");
  args.insert(args.end(), initial.begin(), initial.end());
  const ChildRun run = runChild(args, (dir / "calibrate.log").string());
  o.seconds = run.seconds;
  o.peak_mb = run.peak_mb;
  if (!fs::exists(out / "calibration.json")) return o;
  o.ran = true;
  o.reported_ok = run.exit_code == 0;
  const auto calibration = nlohmann::json::parse(std::ifstream(out / "calibration.json"));
  if (calibration.contains("uncertainty")) {
    auto rootSumSquare = [](const nlohmann::json& v) { return std::hypot(double(v[0]), double(v[1]), double(v[2])); };
    o.sd_deg = rootSumSquare(calibration["uncertainty"]["std_rotation_deg"]);
    o.sd_m = rootSumSquare(calibration["uncertainty"]["std_translation_m"]);
  }

  std::vector<std::string> eval{raves::bench::cliPath(), "--quiet", "evaluate", "--extrinsic",
                                (out / "calibration.json").string(), "--ground-truth", c.ground_truth, "--json",
                                (out / "evaluation.json").string()};
  if (!c.board.empty()) {
    for (const auto& cloud : c.clouds) eval.insert(eval.end(), {"--cloud", cloud});
    eval.insert(eval.end(), {"--image", c.image, "--camera", c.camera});
    eval.insert(eval.end(), c.board.begin(), c.board.end());
  }
  runChild(eval, (dir / "evaluate.log").string());
  std::ifstream in(out / "evaluation.json");
  if (!in) return o;
  const auto j = nlohmann::json::parse(in);
  o.rotation_deg = j.value("rotation_error_deg", -1.0);
  o.translation_m = j.value("translation_error_m", -1.0);
  if (j.contains("nre_px")) o.nre_px = j["nre_px"].get<double>();
  return o;
}

void printRow(const Outcome& o) {
  char nre[16] = "-", sd_deg[16] = "-", sd_cm[16] = "-";
  if (o.nre_px) std::snprintf(nre, sizeof nre, "%.2f", *o.nre_px);
  if (o.sd_deg) std::snprintf(sd_deg, sizeof sd_deg, "%.3f", *o.sd_deg);
  if (o.sd_m) std::snprintf(sd_cm, sizeof sd_cm, "%.1f", 100 * *o.sd_m);
  std::printf("%-46s %8.3f %9.2f %7s %7s %7s %7.1f %8.0f  %s\n", o.name.c_str(), o.rotation_deg, 100 * o.translation_m,
              sd_deg, sd_cm, nre, o.seconds, o.peak_mb,
              !o.ran ? "no result" : o.success() ? (o.reported_ok ? "ok" : "ok (reported failed)")
                                                  : (o.reported_ok ? "WRONG (reported ok)" : "failed (reported)"));
  std::fflush(stdout);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void summarise(const char* label, const std::vector<Outcome>& rows) {
  if (rows.empty()) return;
  std::vector<double> rot, trans, nre, time, mem;
  int success = 0;
  for (const auto& o : rows) {
    success += o.success();
    if (o.rotation_deg >= 0) rot.push_back(o.rotation_deg), trans.push_back(o.translation_m);
    if (o.nre_px) nre.push_back(*o.nre_px);
    time.push_back(o.seconds);
    mem.push_back(o.peak_mb);
  }
  std::printf("%s: success %d/%zu (%.0f%%)", label, success, rows.size(),
              100.0 * success / rows.size());
  if (!rot.empty())
    std::printf(", median %.3f deg / %.1f cm, worst %.2f deg / %.1f cm", median(rot), 100 * median(trans),
                *std::max_element(rot.begin(), rot.end()), 100 * *std::max_element(trans.begin(), trans.end()));
  if (!nre.empty()) std::printf(", median NRE %.2f px", median(nre));
  // An honest uncertainty puts the error within three reported standard deviations.
  int with_sd = 0, covered = 0;
  for (const auto& o : rows) {
    if (!o.sd_deg || o.rotation_deg < 0) continue;
    ++with_sd;
    covered += o.rotation_deg <= 3 * *o.sd_deg && o.translation_m <= 3 * *o.sd_m;
  }
  if (with_sd) std::printf(", error within 3 reported sd %d/%d", covered, with_sd);
  std::printf(", median time %.1f s, peak memory %.0f MB\n", median(time), *std::max_element(mem.begin(), mem.end()));
}

}  // namespace

int main(int argc, char** argv) {
  fs::path cases_file = fs::path(RAVES_BENCH_DIR) / "accuracy_cases.txt", data = RAVES_SHARED_DATA_DIR;
  fs::path work = fs::temp_directory_path() / ("raves_accuracy_" + std::to_string(getpid()));
  bool short_mode = false, real = true, ablation = false, image_sweep_only = false;
  std::optional<Guess> guess;
  std::string trust;  // calibrate's --initial-trust, "DEG,M"; empty: its default
  std::optional<Eigen::Vector3d> vehicle_frame;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cases" && i + 1 < argc) cases_file = argv[++i];
    else if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--work" && i + 1 < argc) work = argv[++i];
    else if (a == "--short") short_mode = true;
    else if (a == "--no-real") real = false;
    else if (a == "--ablation") ablation = true;
    else if (a == "--image-sweep") image_sweep_only = true;
    else if (a == "--guess" && i + 2 < argc) {
      guess = Guess{std::atof(argv[i + 1]), std::atof(argv[i + 2])};
      i += 2;
    } else if (a == "--guess-no-translation" && i + 1 < argc) {
      guess = Guess{std::atof(argv[++i]), 0.0, true};
    } else if (a == "--trust" && i + 2 < argc) {
      trust = std::string(argv[i + 1]) + "," + argv[i + 2];
      i += 2;
    } else if (a == "--vehicle-frame" && i + 3 < argc) {
      vehicle_frame = Eigen::Vector3d(std::atof(argv[i + 1]), std::atof(argv[i + 2]), std::atof(argv[i + 3]));
      i += 3;
    } else {
      std::fprintf(stderr, "usage: accuracy [--cases FILE] [--data DIR] [--short] [--no-real] [--ablation] [--guess DEG METRES] "
                           "[--guess-no-translation DEG] [--trust DEG METRES] [--image-sweep] [--vehicle-frame X Y Z] "
                           "[--work DIR]\n");
      return 2;
    }
  }
  std::ifstream in(cases_file);
  if (!in) {
    std::fprintf(stderr, "accuracy: cannot read %s\n", cases_file.string().c_str());
    return 1;
  }
  std::vector<Case> cases;
  int simulated = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (short_mode && simulated == 2) break;
    if (auto c = simulatedCase(line, work / ("sim_" + std::to_string(simulated)), image_sweep_only)) cases.push_back(*c);
    else std::printf("simulation failed: %s\n", line.c_str());
    ++simulated;
  }
  if (real) {
    auto pairs = realCases(data, work / "real");
    if (pairs.empty()) std::printf("no real data at %s\n", data.string().c_str());
    if (short_mode && pairs.size() > 1) pairs.resize(1);
    cases.insert(cases.end(), pairs.begin(), pairs.end());
  }

  if (vehicle_frame) {
    std::printf("clouds in a vehicle frame, the LiDAR at [%.2f %.2f %.2f] m\n", vehicle_frame->x(), vehicle_frame->y(),
                vehicle_frame->z());
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const fs::path dir = work / ("vehicle_" + std::to_string(k));
      fs::create_directories(dir);
      cases[k] = inVehicleFrame(cases[k], *vehicle_frame, dir);
    }
  }
  if (guess && guess->zero_translation) std::printf("initial guess: ground truth %.1f deg off, translation 0\n", guess->degrees);
  else if (guess) std::printf("initial guess: ground truth %.1f deg and %.2f m off\n", guess->degrees, guess->metres);
  if (guess && !trust.empty()) std::printf("trusted to %s (deg, m)\n", trust.c_str());
  std::printf("%-46s %8s %9s %7s %7s %7s %7s %8s  %s\n", "case", "rot_deg", "trans_cm", "sd_deg", "sd_cm", "nre_px",
              "time_s", "peak_MB",
              "status");
  std::vector<Outcome> weighted, unweighted, sim_rows, real_rows;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const fs::path dir = work / ("run_" + std::to_string(k));
    fs::create_directories(dir);
    std::vector<std::string> initial;
    if (guess) initial = {"--initial", writeGuess(cases[k], *guess, unsigned(k + 1), dir)};
    if (guess && !trust.empty()) initial.insert(initial.end(), {"--initial-trust", trust});
    const Outcome o = runCase(cases[k], dir, true, initial);
    printRow(o);
    weighted.push_back(o);
    (o.real ? real_rows : sim_rows).push_back(o);
    if (ablation) {
      unweighted.push_back(runCase(cases[k], dir, false, initial));
      printRow(unweighted.back());
    }
  }
  std::printf("\nsuccess: simulated < 1 deg and < 10 cm, real < 2 deg and < 20 cm\n");
  summarise("simulated", sim_rows);
  summarise("real", real_rows);
  summarise("all", weighted);
  if (ablation) summarise("all, no distribution weights", unweighted);
  std::printf("(work files in %s)\n", work.string().c_str());
  // A calibration that ends without calibration.json crashed: that fails the benchmark (a wrong answer does not).
  const bool crashed = std::any_of(weighted.begin(), weighted.end(), [](const Outcome& o) { return !o.ran; });
  return crashed || cases.empty() ? 1 : 0;
}
