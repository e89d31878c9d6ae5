#include "raves/mapping/deskew.hpp"

#include <stdexcept>

namespace raves::mapping {

PointCloud deskew(const PointCloud& cloud, const std::vector<double>& phases, const Vector6d& twist) {
  if (phases.size() != cloud.size()) throw std::logic_error("deskew: one phase per point is needed");
  PointCloud out = cloud;
  if (twist.isZero()) return out;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    out.points[i] = (expSE3(phases[i] * twist) * cloud.points[i].cast<double>()).cast<float>();
  return out;
}

Vector6d sweepTwist(const std::vector<Eigen::Isometry3d>& T_map_mid, std::size_t k) {
  // Mean of the body-frame motions into and out of sweep k (equal for a constant screw motion).
  Vector6d sum = Vector6d::Zero();
  int count = 0;
  if (k > 0) sum += logSE3(T_map_mid[k - 1].inverse() * T_map_mid[k]), ++count;
  if (k + 1 < T_map_mid.size()) sum += logSE3(T_map_mid[k].inverse() * T_map_mid[k + 1]), ++count;
  return count == 0 ? sum : Vector6d(sum / count);
}

}  // namespace raves::mapping
