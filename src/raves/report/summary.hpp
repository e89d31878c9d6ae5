#pragma once
// The short human summary printed after a calibration.
#include <string>

#include "raves/core/calibration_result.hpp"

namespace raves {

/// A few lines: status, T_camera_lidar as translation + roll/pitch/yaw, per-axis standard deviations, feature
/// counts, time per stage, warnings.
std::string calibrationSummary(const CalibrationResult& result);

}  // namespace raves
