#include "dense_cloud.hpp"

#include <spdlog/spdlog.h>

#include "progress.hpp"
#include "raves/mapping/static_accumulation.hpp"

namespace raves::cli {

PointCloud accumulateScans(const std::vector<PointCloud>& scans) {
  if (scans.size() == 1) return scans.front();
  mapping::StaticAccumulation merged = mapping::accumulateStatic(scans);
  spdlog::info("accumulated {} scans: {} points, {} removed as moving", scans.size(), merged.cloud.size(), merged.removed);
  return std::move(merged.cloud);
}

mapping::LocalMap buildMap(const std::vector<PointCloud>& sweeps, mapping::LocalMapOptions options) {
  Progress progress;
  options.progress = [&](const std::string& stage, double fraction) { progress.update(stage, fraction); };
  mapping::LocalMap map = mapping::buildLocalMap(sweeps, options);
  progress.finish();
  double path = 0, rms = 0;
  for (std::size_t k = 1; k < map.trajectory.size(); ++k)
    path += (map.trajectory[k].T_map_lidar.translation() - map.trajectory[k - 1].T_map_lidar.translation()).norm();
  for (const auto& m : map.trajectory) rms += m.rms_m / double(map.trajectory.size());
  spdlog::info("local map of {} sweeps in the frame of sweep {}: {} points, {} removed as moving; {:.2f} m travelled, "
               "mean registration RMS {:.1f} cm",
               sweeps.size(), map.reference_sweep, map.cloud.size(), map.removed, path, 100 * rms);
  return map;
}

}  // namespace raves::cli
