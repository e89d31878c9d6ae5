#pragma once
// The simulator's top level: options in, a complete synthetic case out (clouds, image, camera, exact
// ground truth, board corners, trajectory), in memory. Time zero is the image exposure; the reference frame
// of the trajectory is the LiDAR's pose then. Sweep k covers [(k - image_frame - 1/2) T, (k - image_frame + 1/2) T)
// of world time, with T one revolution (spinning) or the integration time (rosette), so the image is taken
// in the middle of its sweep, when a spinning LiDAR faces forward.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"
#include "raves/sim/camera_sim.hpp"
#include "raves/sim/lidar_models.hpp"
#include "raves/sim/scene_generator.hpp"
#include "raves/sim/trajectory.hpp"

namespace raves::sim {

struct SimulationOptions {
  SceneKind scene = SceneKind::Outdoor;
  bool checkerboard = false;  ///< add a calibration board in view of both sensors
  LidarKind lidar = LidarKind::LivoxAvia;
  CameraKind camera = CameraKind::Pinhole;
  std::uint64_t seed = 0;

  std::optional<Eigen::Isometry3d> extrinsic;  ///< T_camera_lidar; absent: defaultMounting() or random
  bool random_extrinsic = false;
  double min_overlap = 0.5;  ///< for random mountings, see mounting.hpp
  /// Where no random mounting reaches `min_overlap`, hold to 80 % of the best one reached instead of failing.
  bool lower_unreachable_overlap = false;

  int frames = 1;
  MotionKind motion = MotionKind::Static;
  std::optional<int> image_frame;  ///< default frames / 2
  int movers = 0;
  double integration_s = 0.1;  ///< rosette LiDAR: seconds per frame (spinning ones: one revolution)
  std::optional<std::array<double, 2>> azimuth_window_deg;  ///< spinning LiDARs, see LidarModel

  double image_scale = 1.0;
  std::optional<int> image_width;  ///< wins over image_scale

  bool camera_noise = true;
  bool vignetting = true;
  bool lidar_noise = true;    ///< range and intensity noise
  bool mixed_points = true;   ///< beam divergence at depth edges
  bool random_dropouts = true;

  /// Everything exact: no sensor noise, vignetting, mixed points or random dropouts (for geometric tests).
  SimulationOptions& noiseFree() {
    camera_noise = vignetting = lidar_noise = mixed_points = random_dropouts = false;
    return *this;
  }
};

/// LiDAR pose at the start and end of one sweep, in the reference frame (LiDAR at the image exposure).
struct SweepPose {
  double t_start = 0, t_end = 0;  ///< world time, seconds
  Eigen::Isometry3d T_ref_lidar_start = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_ref_lidar_end = Eigen::Isometry3d::Identity();
};

struct SimulatedCase {
  SimulationOptions options;
  LidarModel lidar;
  std::shared_ptr<const CameraModel> camera;
  std::vector<PointCloud> clouds;  ///< one per frame, each in the LiDAR frame at each point's firing time
  ImageU8 image;                   ///< BGR
  int image_frame = 0;
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();  ///< the ground truth
  double overlap = 0;              ///< of the mounting, see mounting.hpp
  int mounting_attempts = 0;       ///< random mountings: draws until the overlap rule held
  std::vector<SweepPose> trajectory;

  std::optional<CheckerboardTarget> checkerboard;     ///< corners_world in the world frame
  std::vector<Eigen::Vector3d> board_corners_lidar;   ///< the same corners in the reference LiDAR frame
  std::vector<Eigen::Vector2d> board_corners_pixel;   ///< and projected into the image (nan when not imaged)

  std::vector<MoverInfo> movers;
  Eigen::Isometry3d T_world_lidar = Eigen::Isometry3d::Identity();  ///< at the image exposure
  std::size_t primitive_count = 0;
};

/// Throws InputError for inconsistent options (no frames, image frame out of range, bad sizes).
SimulatedCase simulate(const SimulationOptions& options);

}  // namespace raves::sim
