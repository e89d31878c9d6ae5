#include "raves/features/direction_cone.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace raves {

namespace {

bool hasDirection(double range) { return range > 0 && std::isfinite(range); }

}  // namespace

DirectionCone directionCone(const PointCloud& cloud, double quantile, std::size_t stride) {
  DirectionCone cone;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : cloud.points) {
    const double r = p.norm();
    if (hasDirection(r)) sum += p.cast<double>() / r, ++cone.points;
  }
  if (cone.points == 0) return cone;
  if (!(sum.norm() > 0)) {  // directions all around cancel out: no axis, no cone
    cone.half_angle_rad = std::numbers::pi;
    return cone;
  }
  cone.axis = sum.normalized();
  // Single precision is ample for a quantile of angles, and halves the memory of a large cloud's.
  const std::size_t every = std::max<std::size_t>(1, stride);
  std::vector<float> angles;
  angles.reserve(cloud.size() / every + 1);
  for (std::size_t i = 0; i < cloud.size(); i += every) {
    const double r = cloud.points[i].norm();
    if (hasDirection(r))
      angles.push_back(float(std::acos(std::clamp(cone.axis.dot(cloud.points[i].cast<double>() / r), -1.0, 1.0))));
  }
  if (angles.empty()) return cone;
  const auto q = angles.begin() + std::ptrdiff_t(quantile * double(angles.size() - 1));
  std::nth_element(angles.begin(), q, angles.end());
  cone.half_angle_rad = *q;
  return cone;
}

}  // namespace raves
