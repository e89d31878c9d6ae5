#pragma once
// Writing a simulated case to a directory: cloud.pcd (or cloud_000.pcd, cloud_001.pcd, ... for sequences;
// binary PCD with x y z intensity ring time), image.png, camera.yaml (ROS camera_info), ground_truth.json
// ({"T_camera_lidar": 4x4 row-major}) and manifest.json (everything simulated, see manifestJson).
#include <filesystem>
#include <string>

#include "raves/sim/simulation.hpp"

namespace raves::sim {

/// The manifest: options, sensor models, mounting and its overlap, trajectory, movers, board corners and the
/// conventions needed to read the other files. Contains no wall-clock data, so equal seeds give equal bytes.
std::string manifestJson(const SimulatedCase& simulated);

/// Creates `dir` if needed and writes the files above. Throws InputError when a file cannot be written.
void writeSimulatedCase(const SimulatedCase& simulated, const std::filesystem::path& dir);

/// The cloud file name of frame k: "cloud.pcd" for single-frame cases, "cloud_%03d.pcd" otherwise.
std::string cloudFileName(const SimulatedCase& simulated, int frame);

}  // namespace raves::sim
