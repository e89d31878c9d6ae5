#pragma once
// The estimated trajectory of a local map on disk: JSON with everything (mid-sweep, start and end poses,
// twists, registration fit, removed points) and the TUM text format that trajectory tools (evo, rpg) read.
#include <filesystem>

#include "raves/mapping/local_map.hpp"

namespace raves::mapping {

/// {"reference_sweep", "sweep_period_s", "removed_points", "sweeps": [{"index", "time_s", "T_map_lidar",
/// "T_map_lidar_start", "T_map_lidar_end", "twist", "acceleration", "rms_m", "correspondences",
/// "removed_points"}]}; poses are 4x4 row-major; time_s is mid-sweep, relative to the reference sweep's.
void writeTrajectoryJson(const std::filesystem::path& path, const LocalMap& map);

/// One line per sweep: "time tx ty tz qx qy qz qw" of T_map_lidar at mid-sweep, time as in the JSON.
void writeTrajectoryTum(const std::filesystem::path& path, const LocalMap& map);

}  // namespace raves::mapping
