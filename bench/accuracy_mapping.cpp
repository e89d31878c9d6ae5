// Local maps and static accumulation, measured: trajectory error of 10-sweep simulated drives against the
// simulated trajectory (per LiDAR model and seed), time per sweep, points removed as moving; then the real
// KITTI drive (20 sweeps, no ground-truth poses in the data: the estimated motion is printed) and LCE-Calib's
// nine static-rig frames. Usage: accuracy_mapping [--seeds N] [--lidar NAME] [--motion drive|walk] [--real-only]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "raves/io/point_cloud_io.hpp"
#include "raves/mapping/local_map.hpp"
#include "raves/mapping/static_accumulation.hpp"
#include "raves/mapping/trajectory_error.hpp"
#include "raves/sim/simulation.hpp"

using namespace raves;

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void simulatedDrives(const std::string& only_lidar, const std::string& motion, int seeds) {
  // mid: the sweeps' poses; ends: their start and end poses, which add the error of the motion during a sweep.
  std::printf("%-8s %-6s %4s %-8s %9s %9s %9s %9s %8s %8s\n", "lidar", "motion", "seed", "scene", "mid_cm", "mid_deg",
              "ends_cm", "ends_deg", "s/sweep", "removed");
  for (const char* lidar : {"vlp16", "hdl64", "os1-128"}) {
    if (!only_lidar.empty() && only_lidar != lidar) continue;
    for (int seed = 100; seed < 100 + seeds; ++seed) {
      sim::SimulationOptions o;
      o.scene = motion == "walk" ? sim::SceneKind::Indoor : sim::SceneKind::Outdoor;
      o.lidar = sim::parseLidarKind(lidar);
      o.motion = sim::parseMotionKind(motion);
      o.frames = 10;
      o.movers = 3;
      o.image_width = 64;
      o.seed = std::uint64_t(seed);
      const sim::SimulatedCase c = sim::simulate(o);
      const auto start = std::chrono::steady_clock::now();
      const mapping::LocalMap map = mapping::buildLocalMap(c.clouds);
      const double per_sweep = secondsSince(start) / double(c.clouds.size());
      std::vector<Eigen::Isometry3d> ends, true_ends, mids, true_mids;
      for (std::size_t k = 0; k < c.clouds.size(); ++k) {
        const sim::SweepPose& s = c.trajectory[k];
        ends.push_back(map.trajectory[k].start());
        ends.push_back(map.trajectory[k].end());
        true_ends.push_back(s.T_ref_lidar_start);
        true_ends.push_back(s.T_ref_lidar_end);
        mids.push_back(map.trajectory[k].T_map_lidar);
        true_mids.push_back(s.T_ref_lidar_start * expSE3(0.5 * logSE3(s.T_ref_lidar_start.inverse() * s.T_ref_lidar_end)));
      }
      const mapping::PoseErrors mid = mapping::poseErrors(mids, true_mids), end = mapping::poseErrors(ends, true_ends);
      std::printf("%-8s %-6s %4d %-8s %9.2f %9.3f %9.2f %9.3f %8.2f %8zu\n", lidar, motion.c_str(), seed,
                  sim::sceneKindName(o.scene).c_str(), 100 * mid.maxTranslation(), mid.maxRotation(), 100 * end.maxTranslation(),
                  end.maxRotation(), per_sweep, map.removed);
      std::fflush(stdout);
    }
  }
}

void kittiDrive(const std::filesystem::path& dir) {
  std::ifstream in(dir / "cases.json");
  if (!in) return void(std::printf("no data at %s: KITTI and LCE-Calib skipped\n", dir.c_str()));
  const auto cases = nlohmann::json::parse(in)["cases"];
  for (const auto& c : cases) {
    if (c["id"] != "kitti-raw-0926-sequence") continue;
    std::vector<PointCloud> sweeps;
    for (const auto& path : c["sequence"]["lidar"]) sweeps.push_back(readPointCloud(dir / std::string(path)));
    const auto start = std::chrono::steady_clock::now();
    const mapping::LocalMap map = mapping::buildLocalMap(sweeps);
    const double per_sweep = secondsSince(start) / double(sweeps.size());
    std::printf("\nKITTI 2011-09-26 drive, %zu sweeps, map in sweep %d: %zu points, %zu removed as moving, %.2f s/sweep\n",
                sweeps.size(), map.reference_sweep, map.cloud.size(), map.removed, per_sweep);
    std::printf("%5s %9s %9s %9s %9s %8s %8s\n", "sweep", "x_m", "y_m", "z_m", "yaw_deg", "rms_cm", "removed");
    for (std::size_t k = 0; k < map.trajectory.size(); ++k) {
      const auto& m = map.trajectory[k];
      const Eigen::Vector3d t = m.T_map_lidar.translation();
      const double yaw = std::atan2(m.T_map_lidar(1, 0), m.T_map_lidar(0, 0)) * kRadToDeg;
      std::printf("%5zu %9.3f %9.3f %9.3f %9.3f %8.2f %8zu\n", k, t.x(), t.y(), t.z(), yaw, 100 * m.rms_m, m.removed);
    }
  }
  std::vector<PointCloud> frames;
  for (int i = 0; i < 9; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "lcecalib_vlp16/raw_pcd/%05d.pcd", i);
    if (std::filesystem::exists(dir / name)) frames.push_back(readPointCloud(dir / name));
  }
  if (frames.empty()) return;
  const auto start = std::chrono::steady_clock::now();
  const mapping::StaticAccumulation merged = mapping::accumulateStatic(frames);
  std::printf("\nLCE-Calib static rig, %zu frames: %zu points kept, %zu removed as moving (%.2f s); per frame:", frames.size(),
              merged.cloud.size(), merged.removed, secondsSince(start));
  for (std::size_t r : merged.removed_per_scan) std::printf(" %zu", r);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 3;
  std::string lidar, motion = "drive";
  bool real_only = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc) seeds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--lidar") && i + 1 < argc) lidar = argv[++i];
    else if (!std::strcmp(argv[i], "--motion") && i + 1 < argc) motion = argv[++i];
    else if (!std::strcmp(argv[i], "--real-only")) real_only = true;
  }
  if (!real_only) simulatedDrives(lidar, motion, seeds);
  kittiDrive(RAVES_SHARED_DATA_DIR);
  return 0;
}
