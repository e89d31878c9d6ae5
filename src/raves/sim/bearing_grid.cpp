#include "raves/sim/bearing_grid.hpp"

#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

namespace raves::sim {

BearingGrid::BearingGrid(const CameraModel& camera) : camera_(camera) {
  // Nodes at pixel positions -1, -1 + kStep, ... so that sub-pixel samples at the image's rim are inside.
  columns_ = (camera.width() + 1) / kStep + 2;
  rows_ = (camera.height() + 1) / kStep + 2;
  nodes_.resize(std::size_t(columns_) * rows_);
  tbb::parallel_for(0, rows_, [&](int j) {
    for (int i = 0; i < columns_; ++i) {
      const auto b = camera.unproject(Eigen::Vector2d(-1.0 + i * kStep, -1.0 + j * kStep));
      nodes_[std::size_t(j) * columns_ + i] =
          b ? Eigen::Vector3f(b->cast<float>()) : Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
    }
  });
}

std::optional<Eigen::Vector3f> BearingGrid::operator()(double x, double y) const {
  const double gx = (x + 1.0) / kStep, gy = (y + 1.0) / kStep;
  const int i = int(std::floor(gx)), j = int(std::floor(gy));
  if (i >= 0 && j >= 0 && i + 1 < columns_ && j + 1 < rows_) {
    const float fx = float(gx - i), fy = float(gy - j);
    const Eigen::Vector3f* row = &nodes_[std::size_t(j) * columns_ + i];
    const Eigen::Vector3f top = row[0] + fx * (row[1] - row[0]);
    const Eigen::Vector3f bottom = row[columns_] + fx * (row[columns_ + 1] - row[columns_]);
    const Eigen::Vector3f b = top + fy * (bottom - top);
    if (b.allFinite()) return b.normalized();
  }
  const auto exact = camera_.unproject(Eigen::Vector2d(x, y));
  if (!exact) return std::nullopt;
  return exact->cast<float>();
}

}  // namespace raves::sim
