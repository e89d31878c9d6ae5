#pragma once
// Random scenes per seed: where the rig stands, what surrounds it, how it is lit. The rig (LiDAR) stands at
// the world origin, `rig_height` above the ground, heading along world +x at the image exposure; the
// generators keep a corridor along x free so that `walk` and `drive` motions do not pass through objects.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "raves/sim/random.hpp"
#include "raves/sim/scene.hpp"

namespace raves::sim {

enum class SceneKind { Indoor, Outdoor, SemiStructured };

SceneKind parseSceneKind(const std::string& name);  ///< throws InputError on unknown names
std::string sceneKindName(SceneKind kind);

struct GeneratedScene {
  Scene scene;
  double rig_height = 1.5;  ///< metres above the ground
};

GeneratedScene generateScene(SceneKind kind, std::uint64_t seed);

/// A calibration board with its exact inner-corner positions (world frame, on the front face).
struct CheckerboardTarget {
  int inner_cols = 0, inner_rows = 0;  ///< inner corners along the board's width and height
  double square = 0.0;                 ///< metres
  std::vector<Eigen::Vector3d> corners_world;  ///< row by row, inner_cols per row, from the board's top-left
};

/// Adds a board on a stand centred at `centre`, its front face towards `facing` (unit), upright.
CheckerboardTarget addCheckerboard(Scene& scene, const Eigen::Vector3f& centre, const Eigen::Vector3f& facing, Rng& rng);

/// Describes one moving object for the manifest.
struct MoverInfo {
  std::string kind;  ///< "person" or "car"
  Eigen::Vector3f position;  ///< at time zero
  Eigen::Vector3f velocity;
};

/// Adds `count` people and cars walking or driving through the view in front of the rig (world +x side).
std::vector<MoverInfo> addMovers(Scene& scene, int count, Rng& rng);

}  // namespace raves::sim
