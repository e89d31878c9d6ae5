#include "raves/mapping/deskew.hpp"

#include <stdexcept>

namespace raves::mapping {

PointCloud deskew(const PointCloud& cloud, const std::vector<double>& phases, const Vector6d& twist,
                  const Vector6d& acceleration) {
  if (phases.size() != cloud.size()) throw std::logic_error("deskew: one phase per point is needed");
  PointCloud out = cloud;
  if (twist.isZero() && acceleration.isZero()) return out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double s = phases[i];
    out.points[i] = (expSE3(s * twist + s * s * acceleration) * cloud.points[i].cast<double>()).cast<float>();
  }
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

Vector6d sweepAcceleration(const std::vector<Eigen::Isometry3d>& T_map_mid, std::size_t k) {
  if (k == 0 || k + 1 >= T_map_mid.size()) return Vector6d::Zero();
  const Vector6d in = logSE3(T_map_mid[k - 1].inverse() * T_map_mid[k]);
  const Vector6d out = logSE3(T_map_mid[k].inverse() * T_map_mid[k + 1]);
  return 0.5 * (out - in);
}

}  // namespace raves::mapping
