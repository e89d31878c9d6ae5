#include "raves/core/calibration_result.hpp"

#include <cmath>

namespace raves {

std::optional<Vector6d> CalibrationResult::standardDeviations() const {
  if (!covariance) return std::nullopt;
  Vector6d sd;
  for (int i = 0; i < 6; ++i) sd[i] = std::sqrt(std::max(0.0, (*covariance)(i, i)));
  sd.head<3>() *= kRadToDeg;
  return sd;
}

}  // namespace raves
