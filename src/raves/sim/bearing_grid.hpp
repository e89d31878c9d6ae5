#pragma once
// Pixel bearings for the renderer without inverting the lens model at every sample. Inverting a distortion
// takes Newton iterations; the bearing field is smooth, so exact bearings every few pixels, interpolated
// bilinearly, agree with the model to a few thousandths of a pixel (tests/sim/test_bearing_grid.cpp measures
// it). Cells that touch pixels without a bearing (outside a fisheye's circle) use the model itself.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "raves/core/camera.hpp"

namespace raves::sim {

class BearingGrid {
 public:
  static constexpr int kStep = 4;  ///< pixels between exact bearings

  explicit BearingGrid(const CameraModel& camera);

  /// The unit bearing (camera frame) of a pixel position, or nothing where the model has none.
  std::optional<Eigen::Vector3f> operator()(double x, double y) const;

 private:
  const CameraModel& camera_;
  int columns_ = 0, rows_ = 0;
  std::vector<Eigen::Vector3f> nodes_;  ///< row-major; NaN where the model has no bearing
};

}  // namespace raves::sim
