#pragma once
// Where a calibration board goes so that a detector can find it and the LiDAR sees it: the whole board in the
// image (with a margin), its squares large enough to resolve, facing the camera within kMaxBoardTiltDeg, nothing
// in front of it or within a hand's breadth behind it for either sensor, inside the LiDAR's field of view, and
// its whole face in direct light from the sun or a lamp. Candidates are drawn near the image centre and tested
// against those rules by ray casting; if the sun lights no candidate (the camera looks into it), the sun is
// turned round to the camera's side, as one would choose the time of day for a calibration.
#include <Eigen/Geometry>
#include <array>

#include "raves/core/camera.hpp"
#include "raves/sim/lidar_models.hpp"
#include "raves/sim/random.hpp"
#include "raves/sim/scene_generator.hpp"

namespace raves::sim {

constexpr double kMaxBoardTiltDeg = 40.0;  ///< between the board's normal and its direction to the camera
constexpr double kMinSquarePixels = 12.0;  ///< a square's side in the image, where the image is large enough

/// The rules, and the names CheckerboardTarget::unmet_rules and the manifest give them.
enum BoardRule { kInView, kResolvable, kFacing, kClearToCamera, kLidarView, kLit, kAboveGround };
constexpr std::array<const char*, 7> kRuleNames = {"in_view",    "resolvable", "facing_camera", "clear_to_camera",
                                                   "lidar_view", "lit",        "above_ground"};

/// Adds a board to `scene` (its movers at time 0 count as obstacles) placed by the rules above. When no
/// candidate meets them all (tiny images, a camera facing a wall at arm's length, a low sun behind the street's
/// buildings from every side), the first that meets most is taken and the others are named in unmet_rules.
CheckerboardTarget placeCheckerboard(Scene& scene, const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                                     const LidarModel& lidar, const Eigen::Isometry3d& T_world_lidar, Rng& rng);

}  // namespace raves::sim
