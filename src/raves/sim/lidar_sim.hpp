#pragma once
// Simulated LiDAR returns: each firing is cast from the sensor's pose at its own time (so a moving rig gets
// the motion distortion a real undeskewed sweep has), with range noise, mixed points where the beam's
// footprint straddles a depth edge, intensity from reflectivity, incidence and range, and dropouts where too
// little light comes back (dark, far or grazing surfaces; sky).
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>

#include "raves/core/point_cloud.hpp"
#include "raves/sim/lidar_models.hpp"
#include "raves/sim/ray_caster.hpp"

namespace raves::sim {

struct LidarSimOptions {
  bool range_noise = true;    ///< Gaussian range noise of the model's sigma, intensity noise
  bool mixed_points = true;   ///< cast the beam footprint (divergence) and mix returns at depth edges
  bool random_dropouts = true;  ///< stochastic detection near the sensitivity limit; off: a hard threshold
  std::uint64_t seed = 0;
};

/// Intensity scale (as Velodyne's calibrated reflectivity): diffuse surfaces 0..100, retro-reflectors 101..255.
constexpr float kMaxDiffuseIntensity = 100.0f;

/// The points of the firings in sensor time [t_begin, t_end), each in the LiDAR frame at its own firing time,
/// with intensity, ring and time (relative to t_begin). World time (of `pose`, T_world_lidar, and of the
/// movers) is sensor time + `clock_offset`.
PointCloud simulateLidar(const RayCaster& caster, const LidarModel& model,
                         const std::function<Eigen::Isometry3d(double)>& pose, double t_begin, double t_end,
                         double clock_offset, const LidarSimOptions& options);

}  // namespace raves::sim
