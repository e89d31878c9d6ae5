#include "raves/report/summary.hpp"

#include <cstdio>
#include <sstream>

namespace raves {

std::string calibrationSummary(const CalibrationResult& r) {
  std::ostringstream s;
  char line[256];
  s << (r.ok ? "calibration: ok" : "calibration: FAILED: " + r.failure_reason) << "\n";
  const Eigen::Vector3d t = r.T_camera_lidar.translation();
  const Eigen::Vector3d rpy = rollPitchYaw(r.T_camera_lidar.rotation()) * kRadToDeg;
  std::snprintf(line, sizeof line, "  T_camera_lidar: t = [%.4f %.4f %.4f] m, roll/pitch/yaw = [%.3f %.3f %.3f] deg\n",
                t.x(), t.y(), t.z(), rpy.x(), rpy.y(), rpy.z());
  s << line;
  if (const auto sd = r.standardDeviations()) {
    std::snprintf(line, sizeof line,
                  "  std. deviation: rotation [%.3f %.3f %.3f] deg, translation [%.1f %.1f %.1f] cm (camera axes)\n",
                  (*sd)[0], (*sd)[1], (*sd)[2], 100 * (*sd)[3], 100 * (*sd)[4], 100 * (*sd)[5]);
    s << line;
  }
  if (!r.feature_counts.empty()) {
    s << "  features:";
    for (const auto& [kind, count] : r.feature_counts) s << " " << kind << "=" << count;
    s << "\n";
  }
  if (!r.stage_seconds.empty()) {
    double total = 0;
    s << "  time:";
    for (const auto& [stage, seconds] : r.stage_seconds) {
      std::snprintf(line, sizeof line, " %s %.2fs", stage.c_str(), seconds);
      s << line;
      total += seconds;
    }
    std::snprintf(line, sizeof line, " (total %.2fs)\n", total);
    s << line;
  }
  for (const auto& w : r.warnings) s << "  warning: " << w << "\n";
  std::string out = s.str();
  if (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

}  // namespace raves
