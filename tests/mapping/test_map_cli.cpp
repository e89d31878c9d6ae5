// The map command end to end: a simulated walk written to disk, its sweeps given as a glob, a map and the
// trajectory files out (also merged with --sway); bad input fails with one line naming it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "raves/core/point_cloud.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "raves/sim/case_writer.hpp"
#include "test_support.hpp"

namespace raves {
namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code;
  std::string stderr_text;
};

CommandResult runMap(const fs::path& dir, const std::string& arguments) {
  const fs::path err = dir / "stderr.txt";
  const std::string command = test::cliPath().string() + " map " + arguments + " 2>" + err.string() + " >/dev/null";
  const int status = std::system(command.c_str());
  std::stringstream text;
  text << std::ifstream(err).rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

fs::path simulatedSequence(const fs::path& dir, sim::MotionKind motion) {
  sim::SimulationOptions o;
  o.scene = sim::SceneKind::Indoor;
  o.lidar = sim::LidarKind::Vlp16;
  o.motion = motion;
  o.frames = 3;
  o.image_width = 64;
  o.seed = 2;
  sim::writeSimulatedCase(sim::simulate(o), dir / "case");
  return dir / "case";
}

TEST(MapCommand, GlobOfSweepsToMapAndTrajectory) {
  const fs::path dir = test::scratchDir();
  const fs::path sweeps = simulatedSequence(dir, sim::MotionKind::Walk);
  const CommandResult r = runMap(dir, "--cloud '" + (sweeps / "cloud_*.pcd").string() + "' --image-sweep 0 --out " +
                                          (dir / "out" / "map.pcd").string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_GT(readPointCloud(dir / "out" / "map.pcd").size(), 10000u);
  std::ifstream json_in(dir / "out" / "map_trajectory.json");
  const nlohmann::json trajectory = nlohmann::json::parse(json_in);
  EXPECT_EQ(trajectory["reference_sweep"], 0);
  ASSERT_EQ(trajectory["sweeps"].size(), 3u);
  // Walking forwards (+x) at about 1.2 m/s: the last sweep 0.2 s after the reference, about 0.25 m ahead.
  EXPECT_NEAR(double(trajectory["sweeps"][2]["T_map_lidar"][0][3]), 0.25, 0.08);
  std::ifstream tum(dir / "out" / "map_trajectory.tum");
  std::string line;
  int lines = 0;
  while (std::getline(tum, line)) lines += line.empty() || line[0] == '#' ? 0 : 1;
  EXPECT_EQ(lines, 3);
  // Merged with --sway, the middle sweep (with a neighbour on each side) gets its motion's change, the ends none.
  ASSERT_EQ(runMap(dir, "--sway --cloud '" + (sweeps / "cloud_*.pcd").string() + "' --out " + (dir / "sway.pcd").string())
                .exit_code,
            0);
  std::ifstream sway_in(dir / "sway_trajectory.json");
  const nlohmann::json swayed = nlohmann::json::parse(sway_in)["sweeps"];
  double change = 0;
  for (int k = 0; k < 6; ++k) {
    change += std::abs(double(swayed[1]["acceleration"][k]));
    EXPECT_EQ(double(swayed[0]["acceleration"][k]), 0.0);
    EXPECT_EQ(double(trajectory["sweeps"][1]["acceleration"][k]), 0.0);
  }
  EXPECT_GT(change, 0.0);
}

TEST(MapCommand, StaticScansFromADirectory) {
  const fs::path dir = test::scratchDir();
  const fs::path sweeps = simulatedSequence(dir, sim::MotionKind::Static);
  const CommandResult r = runMap(dir, "--static --cloud " + sweeps.string() + " --out " + (dir / "merged.ply").string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_TRUE(fs::exists(dir / "merged.ply"));
  EXPECT_FALSE(fs::exists(dir / "merged_trajectory.json"));
}

Eigen::Isometry3d rowMajorPose(const nlohmann::json& m) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = m[r][c];
  return Eigen::Isometry3d(M);
}

// Sweeps stored in a vehicle's frame, without per-point times (so their phase is read from azimuths about the
// LiDAR): the map's trajectory is the one mapped from the LiDAR itself, seen from the vehicle's origin.
TEST(MapCommand, SweepsInAVehicleFrameAreMappedFromTheirLidar) {
  const fs::path dir = test::scratchDir();
  const fs::path sweeps = simulatedSequence(dir, sim::MotionKind::Walk);
  const Eigen::Vector3d lidar_in_vehicle(1.2, -0.4, 1.8);
  std::string own, moved;
  for (int k = 0; k < 3; ++k) {
    PointCloud cloud = readPointCloud(sweeps / ("cloud_00" + std::to_string(k) + ".pcd"));
    cloud.time.clear();
    const std::string name = "sweep_" + std::to_string(k) + ".pcd";
    writePcd(dir / name, cloud);
    own += " --cloud " + (dir / name).string();
    translate(cloud, lidar_in_vehicle);
    writePcd(dir / ("vehicle_" + name), cloud);
    moved += " --cloud " + (dir / ("vehicle_" + name)).string();
  }
  ASSERT_EQ(runMap(dir, own + " --out " + (dir / "own.pcd").string()).exit_code, 0);
  const CommandResult r = runMap(dir, moved + " --out " + (dir / "vehicle.pcd").string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  auto sweepsOf = [&](const std::string& name) {
    std::ifstream in(dir / (name + "_trajectory.json"));
    return nlohmann::json::parse(in)["sweeps"];
  };
  const nlohmann::json a = sweepsOf("own"), b = sweepsOf("vehicle");
  Eigen::Isometry3d lidar = Eigen::Isometry3d::Identity();
  lidar.translation() = lidar_in_vehicle;
  for (int k = 0; k < 3; ++k)
    for (const char* pose : {"T_map_lidar_start", "T_map_lidar_end"}) {
      const Eigen::Isometry3d expected = lidar * rowMajorPose(a[k][pose]) * lidar.inverse();
      const Eigen::Isometry3d got = rowMajorPose(b[k][pose]);
      EXPECT_LT((got.translation() - expected.translation()).norm(), 0.005) << "sweep " << k << " " << pose;
      EXPECT_LT(Eigen::AngleAxisd(got.rotation() * expected.rotation().transpose()).angle(), 1e-3);
    }
}

TEST(MapCommand, OneLineErrors) {
  const fs::path dir = test::scratchDir();
  CommandResult r = runMap(dir, "--cloud " + (dir / "nothing_*.pcd").string() + " --out " + (dir / "map.pcd").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("nothing_*.pcd: no .pcd, .ply or .bin"), std::string::npos) << r.stderr_text;
  const fs::path sweeps = simulatedSequence(dir, sim::MotionKind::Walk);
  r = runMap(dir, "--cloud " + sweeps.string() + " --image-sweep 7 --out " + (dir / "map.pcd").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("--image-sweep: must be in [0, 3)"), std::string::npos) << r.stderr_text;
  r = runMap(dir, "--cloud " + sweeps.string() + " --sway --no-deskew --out " + (dir / "map.pcd").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("--no-deskew excludes --sway"), std::string::npos) << r.stderr_text;
}

}  // namespace
}  // namespace raves
