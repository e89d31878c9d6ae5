#include "raves/sim/simulation.hpp"

#include <cmath>
#include <limits>

#include "raves/core/error.hpp"
#include "raves/sim/board_placement.hpp"
#include "raves/sim/lidar_sim.hpp"
#include "raves/sim/mounting.hpp"
#include "raves/sim/random.hpp"
#include "raves/sim/ray_caster.hpp"

namespace raves::sim {
SimulatedCase simulate(const SimulationOptions& options) {
  if (options.frames < 1) throw InputError("--frames", "must be at least 1");
  const int image_frame = options.image_frame.value_or(options.frames / 2);
  if (image_frame < 0 || image_frame >= options.frames) throw InputError("--image-frame", "must be in [0, frames)");
  if (options.movers < 0) throw InputError("--movers", "must not be negative");
  if (!(options.integration_s > 0) || options.integration_s > 60) throw InputError("--integration", "must be in (0, 60] s");
  if (options.extrinsic && options.random_extrinsic)
    throw InputError("--extrinsic", "give either an extrinsic or --random-extrinsic, not both");

  SimulatedCase c;
  c.options = options;
  c.image_frame = image_frame;
  c.lidar = lidarModel(options.lidar);
  if (options.azimuth_window_deg) {
    if (!c.lidar.spinning) throw InputError("--azimuth-window", "only spinning LiDARs have an azimuth window");
    c.lidar.azimuth_window_deg = options.azimuth_window_deg;
  }
  c.camera = makeCamera(options.camera, options.image_scale, options.image_width);
  Rng rng(hash64(options.seed, 0x51a));

  GeneratedScene generated = generateScene(options.scene, options.seed);
  if (options.extrinsic) {
    c.T_camera_lidar = *options.extrinsic;
  } else if (options.random_extrinsic) {
    Rng mount_rng = rng.fork(1);
    const Mounting m = randomMounting(*c.camera, c.lidar, options.min_overlap, mount_rng,
                                      options.lower_unreachable_overlap);
    c.T_camera_lidar = m.T_camera_lidar;
    c.mounting_attempts = m.attempts;
  } else {
    c.T_camera_lidar = defaultMounting();
  }
  c.overlap = overlapFraction(*c.camera, c.lidar, c.T_camera_lidar.linear());

  const Trajectory trajectory(options.motion, generated.rig_height, options.seed);
  c.T_world_lidar = trajectory.pose(0.0);
  const Eigen::Isometry3d T_world_camera = c.T_world_lidar * c.T_camera_lidar.inverse();

  Rng mover_rng = rng.fork(3);
  c.movers = addMovers(generated.scene, options.movers, mover_rng);
  if (options.checkerboard) {  // after the movers, so that none stands in front of it at the exposure
    Rng board_rng = rng.fork(2);
    c.checkerboard = placeCheckerboard(generated.scene, *c.camera, T_world_camera, c.lidar, c.T_world_lidar, board_rng);
  }
  c.primitive_count = generated.scene.primitives.size() + generated.scene.movers.size();

  const RayCaster caster(generated.scene);
  CameraSimOptions cam;
  cam.noise = options.camera_noise;
  cam.vignetting = options.vignetting;
  cam.seed = hash64(options.seed, 0xca3);
  cam.exposure_ev = rng.fork(4).uniform(-0.4, 0.4);
  c.image = renderImage(caster, *c.camera, T_world_camera, cam);

  const double T = c.lidar.spinning ? c.lidar.sweepSeconds() : options.integration_s;
  const double clock_offset = -(image_frame + 0.5) * T;  // world time = sensor time + offset
  const auto pose = [&](double t) { return trajectory.pose(t); };
  const Eigen::Isometry3d T_ref_world = c.T_world_lidar.inverse();
  for (int k = 0; k < options.frames; ++k) {
    LidarSimOptions lo;
    lo.range_noise = options.lidar_noise;
    lo.mixed_points = options.mixed_points;
    lo.random_dropouts = options.random_dropouts;
    lo.seed = hash64(options.seed, 0x11da, std::uint64_t(k));
    c.clouds.push_back(simulateLidar(caster, c.lidar, pose, k * T, (k + 1) * T, clock_offset, lo));
    const double t0 = k * T + clock_offset, t1 = (k + 1) * T + clock_offset;
    c.trajectory.push_back({t0, t1, T_ref_world * trajectory.pose(t0), T_ref_world * trajectory.pose(t1)});
  }

  if (c.checkerboard) {
    for (const Eigen::Vector3d& w : c.checkerboard->corners_world) {
      const Eigen::Vector3d l = T_ref_world * w;
      c.board_corners_lidar.push_back(l);
      const auto px = c.camera->project(c.T_camera_lidar * l);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      c.board_corners_pixel.push_back(px && c.camera->inImage(*px) ? *px : Eigen::Vector2d(nan, nan));
    }
  }
  return c;
}

}  // namespace raves::sim
