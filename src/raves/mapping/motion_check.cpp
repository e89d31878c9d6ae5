#include "raves/mapping/motion_check.hpp"

namespace raves::mapping {

std::optional<MotionJump> largestMotionJump(const LocalMap& map) {
  const auto& t = map.trajectory;
  if (t.size() < 3 || map.period_s <= 0) return std::nullopt;
  MotionJump largest;
  for (std::size_t k = 2; k < t.size(); ++k) {
    const Eigen::Vector3d before = t[k - 1].T_map_lidar.translation() - t[k - 2].T_map_lidar.translation();
    const Eigen::Vector3d after = t[k].T_map_lidar.translation() - t[k - 1].T_map_lidar.translation();
    const double acceleration = (after - before).norm() / (map.period_s * map.period_s);
    if (acceleration > largest.acceleration_mps2) largest = {int(k), acceleration};
  }
  return largest;
}

}  // namespace raves::mapping
