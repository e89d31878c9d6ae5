#include "raves/mapping/sweep_phase.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace raves::mapping {

std::vector<double> sweepPhases(const PointCloud& cloud, const SweepTiming& timing) {
  std::vector<double> phase(cloud.size());
  if (cloud.hasTime()) {
    // Times within one period from zero count from the sweep's start (the first firings may have no return);
    // others (an offset clock) from the earliest point.
    const auto [lo, hi] = std::minmax_element(cloud.time.begin(), cloud.time.end());
    const double start = *lo >= 0 && *hi <= timing.period_s * 1.01 ? 0.0 : *lo;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      phase[i] = std::clamp((cloud.time[i] - start) / timing.period_s - 0.5, -0.5, 0.5);
    return phase;
  }
  // Azimuth pi (facing backwards) at the start, decreasing through 0 (forwards) at mid-sweep.
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    phase[i] = (std::numbers::pi - std::atan2(double(p.y()), double(p.x()))) / (2 * std::numbers::pi) - 0.5;
  }
  return phase;
}

}  // namespace raves::mapping
