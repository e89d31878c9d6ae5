// Accuracy on simulated cases: for each seed, simulates a scene with a random mounting (any rotation), then
// calibrates with no initial guess and with a guess --offset away (default 20 degrees and 0.5 m), and prints a table and a summary.
// Usage: accuracy_sim [FIRST_SEED] [COUNT] [--lidar livox-avia|vlp16|hdl64|os1-128] [--offset DEG METRES]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "raves/calib/calibrate.hpp"
#include "raves/sim/simulation.hpp"

using namespace raves;

namespace {

struct Row {
  double rotation_deg, translation_m;
  bool reported_ok;
};

void summarise(const char* mode, std::vector<Row> rows) {
  if (rows.empty()) return;
  int success = 0, honest_failures = 0;
  std::vector<double> rot, trans;
  for (const auto& r : rows) {
    const bool good = r.rotation_deg < 1.0 && r.translation_m < 0.10;
    success += good;
    honest_failures += !good && !r.reported_ok;
    rot.push_back(r.rotation_deg);
    trans.push_back(r.translation_m);
  }
  std::sort(rot.begin(), rot.end());
  std::sort(trans.begin(), trans.end());
  std::printf("%-8s success %d/%zu (%.0f%%), median %.3f deg / %.1f cm, worst %.2f deg / %.1f cm, failures reported "
              "as failed: %d/%zu\n",
              mode, success, rows.size(), 100.0 * success / rows.size(), rot[rot.size() / 2],
              100 * trans[trans.size() / 2], rot.back(), 100 * trans.back(), honest_failures, rows.size() - success);
}

}  // namespace

int main(int argc, char** argv) {
  const int first = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int count = argc > 2 ? std::atoi(argv[2]) : 6;
  sim::LidarKind lidar = sim::LidarKind::LivoxAvia;
  double offset_deg = 20.0, offset_m = 0.5;
  for (int i = 3; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--lidar")) lidar = sim::parseLidarKind(argv[i + 1]);
    if (!std::strcmp(argv[i], "--offset") && i + 2 < argc) {
      offset_deg = std::atof(argv[i + 1]);
      offset_m = std::atof(argv[i + 2]);
    }
  }
  const sim::SceneKind scenes[] = {sim::SceneKind::Outdoor, sim::SceneKind::Indoor, sim::SceneKind::SemiStructured};
  std::vector<Row> noguess, guessed;
  std::printf("%-6s %-16s %-8s %9s %9s %7s %6s %6s %6s %s\n", "seed", "scene", "mode", "rot_deg", "trans_cm", "time_s",
              "align", "peak", "sd_cm", "status");
  for (int seed = first; seed < first + count; ++seed) {
    sim::SimulationOptions o;
    o.seed = seed;
    o.scene = scenes[seed % 3];
    o.lidar = lidar;
    o.random_extrinsic = true;
    o.integration_s = lidar == sim::LidarKind::LivoxAvia ? 2.0 : 0.1;
    const sim::SimulatedCase c = sim::simulate(o);
    for (const bool with_initial : {false, true}) {
      if (!with_initial && std::getenv("RAVES_SKIP_NOGUESS")) continue;
      CalibrationOptions options;
      if (with_initial) {
        std::mt19937 rng(seed);
        std::normal_distribution<double> n;
        const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
        const Eigen::Vector3d shift = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * offset_m;
        Eigen::Isometry3d guess = c.T_camera_lidar;
        guess.linear() = expSO3(axis * offset_deg * kDegToRad) * guess.rotation();
        guess.translation() += shift;
        options.initial = guess;
      }
      const auto start = std::chrono::steady_clock::now();
      const CalibrationResult r = calibrate(c.clouds.front(), c.image, *c.camera, options);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const Row row{rotationAngleDeg(r.T_camera_lidar.rotation() * c.T_camera_lidar.rotation().transpose()),
                    (r.T_camera_lidar.translation() - c.T_camera_lidar.translation()).norm(), r.ok};
      (with_initial ? guessed : noguess).push_back(row);
      const auto sd = r.standardDeviations();
      std::printf("%-6d %-16s %-8s %9.3f %9.1f %7.1f %6.3f %6.2f %6.1f %s\n", seed, sim::sceneKindName(o.scene).c_str(),
                  with_initial ? "initial" : "noguess", row.rotation_deg, 100 * row.translation_m, seconds,
                  r.statistics.count("alignment_per_visible_point") ? r.statistics.at("alignment_per_visible_point") : 0.0,
                  r.statistics.count("peak_contrast") ? r.statistics.at("peak_contrast") : 0.0,
                  sd ? 100 * sd->tail<3>().maxCoeff() : 0.0,
                  r.ok ? "ok" : ("failed: " + r.failure_reason).c_str());
      std::fflush(stdout);
    }
  }
  summarise("noguess", noguess);
  summarise("initial", guessed);
  return 0;
}
