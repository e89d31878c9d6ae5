#pragma once
// Random scenes per seed: where the rig stands, what surrounds it, how it is lit. The rig (LiDAR) stands at
// the world origin, `rig_height` above the ground, heading along world +x at the image exposure; the
// generators keep a corridor along x free so that `walk` and `drive` motions do not pass through objects.
#include <Eigen/Geometry>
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

/// A calibration board's print: squares along its width and height, their side, and the white border that
/// detectors need around them.
struct CheckerboardDesign {
  int cells_x = 8, cells_y = 6;
  double square = 0.1;  ///< metres
  double margin = 0.1;  ///< metres of white around the squares
  double width() const { return cells_x * square + 2 * margin; }
  double height() const { return cells_y * square + 2 * margin; }
};

/// 7-9 x 5-7 squares of 8-12 cm, with a border of one square.
CheckerboardDesign drawCheckerboardDesign(Rng& rng);

/// A calibration board in the scene, with its exact inner-corner positions.
struct CheckerboardTarget {
  int inner_cols = 0, inner_rows = 0;  ///< inner corners along the board's width and height
  double square = 0.0;                 ///< metres
  double width = 0.0, height = 0.0;    ///< metres, the whole front face
  /// Board frame: origin at the centre of the front face, x along the width, y up the board, z out of the face.
  Eigen::Isometry3d T_world_board = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> corners_world;  ///< row by row, inner_cols per row, from the board's top-left
  std::vector<std::string> unmet_rules;        ///< placement rules it could not be given (board_placement.hpp)
};

/// Adds the board (a thin box whose front face is at T_world_board) on a stand behind it.
CheckerboardTarget addCheckerboard(Scene& scene, const CheckerboardDesign& design, const Eigen::Isometry3d& T_world_board);

/// Describes one moving object for the manifest.
struct MoverInfo {
  std::string kind;  ///< "person" or "car"
  Eigen::Vector3f position;  ///< at time zero
  Eigen::Vector3f velocity;
};

/// Adds `count` people and cars walking or driving through the view in front of the rig (world +x side).
std::vector<MoverInfo> addMovers(Scene& scene, int count, Rng& rng);

}  // namespace raves::sim
