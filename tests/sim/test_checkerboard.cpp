// Calibration boards: placed so that they can be detected (tested over many seeds and mountings, by ray
// casting against the scene with the board in it), found by OpenCV's detector in rendered images, and with
// manifest corners that match the image within half a pixel in noise-free renders.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"
#include "raves/core/transform.hpp"
#include "raves/sim/board_placement.hpp"
#include "raves/sim/mounting.hpp"
#include "raves/sim/ray_caster.hpp"
#include "raves/sim/simulation.hpp"

namespace raves::sim {
namespace {

// OpenCV's sector-based detector as calibration tools call it (normalised image); `accurate`: refined corners.
std::optional<std::vector<cv::Point2f>> detect(const SimulatedCase& c, bool accurate) {
  cv::Mat grey;
  cv::cvtColor(asMat(c.image), grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> found;
  const cv::Size size(c.checkerboard->inner_cols, c.checkerboard->inner_rows);
  const int flags = cv::CALIB_CB_NORMALIZE_IMAGE | (accurate ? cv::CALIB_CB_ACCURACY : 0);
  if (!cv::findChessboardCornersSB(grey, size, found, flags)) return std::nullopt;
  return found;
}

SimulationOptions boardCase(SceneKind scene, std::uint64_t seed) {
  SimulationOptions o;
  o.scene = scene;
  o.checkerboard = true;
  o.lidar = LidarKind::Vlp16;
  o.camera = CameraKind::Pinhole;
  o.image_scale = 0.3;  // 384 x 216: the placement keeps squares 12 px or more where the image allows
  o.seed = seed;
  o.mixed_points = false;
  return o;
}

TEST(Checkerboard, CornersMatchTheRenderedImage) {
  for (auto [scene, seed] : {std::pair{SceneKind::Indoor, 1}, {SceneKind::Indoor, 3}, {SceneKind::Outdoor, 4}}) {
    SimulationOptions o = boardCase(scene, seed);
    o.noiseFree();
    const SimulatedCase c = simulate(o);
    ASSERT_TRUE(c.checkerboard);
    ASSERT_EQ(c.board_corners_pixel.size(), std::size_t(c.checkerboard->inner_cols * c.checkerboard->inner_rows));
    const auto found = detect(c, true);
    ASSERT_TRUE(found) << "board not detected for seed " << seed;
    double worst = 0;
    for (const Eigen::Vector2d& truth : c.board_corners_pixel) {
      ASSERT_TRUE(truth.allFinite());
      double nearest = 1e9;
      for (const cv::Point2f& p : *found) nearest = std::min(nearest, std::hypot(p.x - truth.x(), p.y - truth.y()));
      worst = std::max(worst, nearest);
    }
    EXPECT_LT(worst, 0.5) << "seed " << seed;
    // The LiDAR sees the board too (it is placed where the fields of view overlap).
    int on_board = 0;
    const Eigen::Vector3d centre = 0.5 * (c.board_corners_lidar.front() + c.board_corners_lidar.back());
    for (const auto& p : c.clouds[0].points) on_board += (p.cast<double>() - centre).norm() < 0.3;
    EXPECT_GT(on_board, 10) << "seed " << seed;
  }
}

// Noisy renders, default and random mountings, boards in the sun and in a street's shade: all detected.
TEST(Checkerboard, DetectedAcrossScenesSeedsAndMountings) {
  for (SceneKind scene : {SceneKind::Indoor, SceneKind::Outdoor, SceneKind::SemiStructured})
    for (std::uint64_t seed : {9, 21}) {  // outdoors, seed 9 has no sunlit place: the board stands in shade
      SimulationOptions o = boardCase(scene, seed);
      o.random_extrinsic = seed == 21;
      const SimulatedCase c = simulate(o);
      EXPECT_TRUE(detect(c, false)) << sceneKindName(scene) << " seed " << seed;
    }
}

// The placement rules, checked independently of the placement code: ray casts against the scene with the
// board in it, the corners' projections, and the board's orientation.
struct Placed {
  GeneratedScene generated;
  std::unique_ptr<CameraModel> camera = makeCamera(CameraKind::Pinhole, 0.5);
  LidarModel lidar = lidarModel(LidarKind::Vlp16);
  Eigen::Isometry3d T_world_camera, T_world_lidar;
  CheckerboardTarget board;  // placed for a 640 x 360 image

  Placed(SceneKind scene, std::uint64_t seed, bool random_mounting) : generated(generateScene(scene, seed)) {
    Rng rng(seed);
    const Eigen::Isometry3d T_camera_lidar =
        random_mounting ? randomMounting(*camera, lidar, 0.5, rng).T_camera_lidar : defaultMounting();
    T_world_lidar = Trajectory(MotionKind::Static, generated.rig_height, seed).pose(0.0);
    T_world_camera = T_world_lidar * T_camera_lidar.inverse();
    board = placeCheckerboard(generated.scene, *camera, T_world_camera, lidar, T_world_lidar, rng);
  }

  bool cornersInImage() const {
    for (const Eigen::Vector3d& w : board.corners_world) {
      const auto px = camera->project(T_world_camera.inverse() * w);
      if (!px || !camera->inImage(*px, 3)) return false;
    }
    return true;
  }
  double tiltDeg() const {
    const Eigen::Vector3d to_camera = (T_world_camera.translation() - board.T_world_board.translation()).normalized();
    return std::acos(board.T_world_board.linear().col(2).dot(to_camera)) * kRadToDeg;
  }
  // Each corner is the first thing a ray from `from` meets: nothing occludes the board from there.
  bool cornersVisibleFrom(const Eigen::Vector3d& from) const {
    const RayCaster caster(generated.scene);
    for (const Eigen::Vector3d& w : board.corners_world) {
      const Eigen::Vector3d d = w - from;
      const auto hit = caster.intersect({from.cast<float>(), d.normalized().cast<float>(), 0.0f});
      if (!hit || generated.scene.labels[std::size_t(hit->primitive)] != "checkerboard" || std::abs(hit->distance - d.norm()) > 0.01)
        return false;
    }
    return true;
  }
  bool sunlit() const {
    const RayCaster caster(generated.scene);
    const Eigen::Vector3d normal = board.T_world_board.linear().col(2);
    for (const Eigen::Vector3d& w : board.corners_world)
      if (normal.dot(generated.scene.sun_direction.cast<double>()) <= 0 ||
          caster.occluded({(w + 1e-3 * normal).cast<float>(), generated.scene.sun_direction, 0.0f}, 1e4f))
        return false;
    return true;
  }
};

TEST(Checkerboard, PlacementRulesHoldOverManySeeds) {
  int outdoor = 0, outdoor_sunlit = 0;
  for (SceneKind scene : {SceneKind::Indoor, SceneKind::Outdoor, SceneKind::SemiStructured})
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
      const Placed p(scene, seed, false);
      const std::string name = sceneKindName(scene) + " seed " + std::to_string(seed);
      EXPECT_TRUE(p.cornersInImage()) << name;
      EXPECT_LE(p.tiltDeg(), kMaxBoardTiltDeg + 1e-6) << name;
      EXPECT_TRUE(p.cornersVisibleFrom(p.T_world_camera.translation())) << name;
      EXPECT_TRUE(p.cornersVisibleFrom(p.T_world_lidar.translation())) << name;
      // Only light may be missing, where the street is in shade from every side of the sky.
      for (const std::string& rule : p.board.unmet_rules) EXPECT_EQ(rule, "lit") << name;
      if (scene != SceneKind::Indoor) {
        ++outdoor;
        outdoor_sunlit += p.sunlit();
      }
    }
  std::printf("boards in the sun: %d of %d outdoors\n", outdoor_sunlit, outdoor);
  EXPECT_GE(outdoor_sunlit, 0.9 * outdoor);
}

TEST(Checkerboard, PlacementRulesHoldForRandomMountings) {
  int complete = 0, total = 0;
  for (SceneKind scene : {SceneKind::Indoor, SceneKind::Outdoor, SceneKind::SemiStructured})
    for (std::uint64_t seed = 0; seed < 15; ++seed) {
      const Placed p(scene, seed, true);
      const std::string name = sceneKindName(scene) + " seed " + std::to_string(seed);
      EXPECT_LE(p.tiltDeg(), kMaxBoardTiltDeg + 1e-6) << name;
      EXPECT_TRUE(p.cornersVisibleFrom(p.T_world_camera.translation())) << name;
      ++total;
      complete += p.board.unmet_rules.empty();
    }
  // A randomly turned camera may face a shelf at arm's length: then not all of the board fits in view.
  std::printf("random mountings: every rule met for %d of %d boards\n", complete, total);
  EXPECT_GE(complete, 0.85 * total);
}

}  // namespace
}  // namespace raves::sim
