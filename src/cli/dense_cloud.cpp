#include "dense_cloud.hpp"

#include <spdlog/spdlog.h>

#include "progress.hpp"
#include "raves/features/sensor_origin.hpp"
#include "raves/mapping/motion_check.hpp"
#include "raves/mapping/static_accumulation.hpp"

namespace raves::cli {

namespace {

void moveAll(std::vector<PointCloud>& clouds, const Eigen::Vector3d& by) {
  for (PointCloud& cloud : clouds) translate(cloud, by);
}

}  // namespace

std::optional<Eigen::Vector3d> lidarAwayFromOrigin(const std::vector<PointCloud>& scans) {
  if (scans.size() < 2) return std::nullopt;
  const std::optional<Eigen::Vector3d> position = offsetSpinningOrigin(scans.front());
  if (position)
    spdlog::info("the clouds' LiDAR sits at [{:.2f} {:.2f} {:.2f}] m in their frame (a vehicle frame?): merged as "
                 "seen from there, kept in their frame",
                 position->x(), position->y(), position->z());
  return position;
}

PointCloud accumulateScans(std::vector<PointCloud> scans, const Eigen::Vector3d& lidar_position) {
  if (scans.size() == 1) return std::move(scans.front());
  moveAll(scans, -lidar_position);
  mapping::StaticAccumulation merged = mapping::accumulateStatic(scans);
  spdlog::info("accumulated {} scans: {} points, {} removed as moving", scans.size(), merged.cloud.size(), merged.removed);
  translate(merged.cloud, lidar_position);
  return std::move(merged.cloud);
}

mapping::LocalMap buildMap(std::vector<PointCloud> sweeps, mapping::LocalMapOptions options,
                           const Eigen::Vector3d& lidar_position) {
  Progress progress;
  options.progress = [&](const std::string& stage, double fraction) { progress.update(stage, fraction); };
  moveAll(sweeps, -lidar_position);
  mapping::LocalMap map = mapping::shifted(mapping::buildLocalMap(sweeps, options), lidar_position);
  progress.finish();
  double path = 0, rms = 0;
  for (std::size_t k = 1; k < map.trajectory.size(); ++k)
    path += (map.trajectory[k].T_map_lidar.translation() - map.trajectory[k - 1].T_map_lidar.translation()).norm();
  for (const auto& m : map.trajectory) rms += m.rms_m / double(map.trajectory.size());
  spdlog::info("local map of {} sweeps in the frame of sweep {}: {} points, {} removed as moving; {:.2f} m travelled, "
               "mean registration RMS {:.1f} cm",
               sweeps.size(), map.reference_sweep, map.cloud.size(), map.removed, path, 100 * rms);
  if (const auto jump = mapping::largestMotionJump(map); jump && jump->acceleration_mps2 > mapping::kImplausibleAccelerationMps2)
    spdlog::warn("the local map is not to be trusted: its trajectory changes speed by {:.0f} m/s^2 at sweep {}, which no "
                 "rig does; a sweep was registered in the wrong place, and what is built on this map is wrong with it",
                 jump->acceleration_mps2, jump->sweep);
  return map;
}

}  // namespace raves::cli
