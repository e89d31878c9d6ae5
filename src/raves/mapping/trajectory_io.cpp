#include "raves/mapping/trajectory_io.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "raves/core/error.hpp"
#include "raves/core/transform.hpp"

namespace raves::mapping {
namespace {

nlohmann::json rowMajor(const Eigen::Isometry3d& T) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return rows;
}

double sweepTime(const LocalMap& map, std::size_t k) { return (double(k) - map.reference_sweep) * map.period_s; }

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw InputError(path.string(), "cannot be written");
}

}  // namespace

void writeTrajectoryJson(const std::filesystem::path& path, const LocalMap& map) {
  nlohmann::json sweeps = nlohmann::json::array();
  for (std::size_t k = 0; k < map.trajectory.size(); ++k) {
    const SweepMotion& m = map.trajectory[k];
    sweeps.push_back({{"index", k},
                      {"time_s", sweepTime(map, k)},
                      {"T_map_lidar", rowMajor(m.T_map_lidar)},
                      {"T_map_lidar_start", rowMajor(m.start())},
                      {"T_map_lidar_end", rowMajor(m.end())},
                      {"twist", std::vector<double>(m.twist.data(), m.twist.data() + 6)},
                      {"acceleration", std::vector<double>(m.acceleration.data(), m.acceleration.data() + 6)},
                      {"rms_m", m.rms_m},
                      {"correspondences", m.correspondences},
                      {"removed_points", m.removed}});
  }
  const nlohmann::json doc{{"reference_sweep", map.reference_sweep},
                           {"sweep_period_s", map.period_s},
                           {"removed_points", map.removed},
                           {"sweeps", sweeps}};
  writeText(path, doc.dump(2) + "\n");
}

void writeTrajectoryTum(const std::filesystem::path& path, const LocalMap& map) {
  std::string text = "# time tx ty tz qx qy qz qw (T_map_lidar at mid-sweep; map = sweep " +
                     std::to_string(map.reference_sweep) + ")\n";
  for (std::size_t k = 0; k < map.trajectory.size(); ++k) {
    const Eigen::Isometry3d& T = map.trajectory[k].T_map_lidar;
    const Eigen::Vector3d t = T.translation();
    const Eigen::Vector4d q = quaternionXYZW(T.linear());
    char line[256];
    std::snprintf(line, sizeof line, "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", sweepTime(map, k), t.x(), t.y(), t.z(),
                  q(0), q(1), q(2), q(3));
    text += line;
  }
  writeText(path, text);
}

}  // namespace raves::mapping
