#pragma once
// Pixel bearings for the renderer without inverting the lens model at every sample. Inverting a distortion
// takes Newton iterations; the bearing field is smooth, so exact bearings every few pixels, interpolated
// bilinearly, agree with the model to a few thousandths of a pixel (tests/sim/test_bearing_grid.cpp measures
// it). Cells that touch pixels without a bearing (outside a fisheye's circle) use the model itself.
#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include "raves/core/camera.hpp"

namespace raves::sim {

class BearingGrid {
 public:
  static constexpr int kStep = 4;  ///< pixels between exact bearings

  explicit BearingGrid(const CameraModel& camera);

  /// The unit bearing (camera frame) of a pixel position, or nothing where the model has none. Inline: it
  /// runs for every camera ray.
  std::optional<Eigen::Vector3f> operator()(double x, double y) const {
    const double gx = (x + 1.0) * (1.0 / kStep), gy = (y + 1.0) * (1.0 / kStep);
    const int i = int(std::floor(gx)), j = int(std::floor(gy));
    if (i >= 0 && j >= 0 && i + 1 < columns_ && j + 1 < rows_) {
      const float fx = float(gx - i), fy = float(gy - j);
      const Eigen::Vector3f* row = &nodes_[std::size_t(j) * columns_ + i];
      const Eigen::Vector3f top = row[0] + fx * (row[1] - row[0]);
      const Eigen::Vector3f bottom = row[columns_] + fx * (row[columns_ + 1] - row[columns_]);
      const Eigen::Vector3f b = top + fy * (bottom - top);
      if (b.allFinite()) return b.normalized();
    }
    return exact(x, y);
  }

 private:
  std::optional<Eigen::Vector3f> exact(double x, double y) const;

  const CameraModel& camera_;
  int columns_ = 0, rows_ = 0;
  std::vector<Eigen::Vector3f> nodes_;  ///< row-major; NaN where the model has no bearing
};

}  // namespace raves::sim
