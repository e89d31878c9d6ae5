#include "raves/sim/bearing_grid.hpp"

#include <tbb/parallel_for.h>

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

std::optional<Eigen::Vector3f> BearingGrid::exact(double x, double y) const {
  const auto b = camera_.unproject(Eigen::Vector2d(x, y));
  if (!b) return std::nullopt;
  return b->cast<float>();
}

}  // namespace raves::sim
