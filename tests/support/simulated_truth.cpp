#include "simulated_truth.hpp"

#include <cmath>

#include "raves/core/transform.hpp"

namespace raves::test {

bool onSimulatedMover(const sim::SimulatedCase& c, const Eigen::Vector3d& world, double t) {
  for (const sim::MoverInfo& m : c.movers) {
    const Eigen::Vector3d d = world - (m.position + m.velocity * float(t)).cast<double>();
    if (m.kind == "person") {
      if (d.head<2>().norm() < 0.3 && world.z() > 0.05 && world.z() < 1.8) return true;
    } else {
      const Eigen::Vector2d heading = m.velocity.head<2>().cast<double>().normalized();
      const double along = d.head<2>().dot(heading), across = d.x() * heading.y() - d.y() * heading.x();
      if (std::abs(along) < 2.3 && std::abs(across) < 1.0 && world.z() > 0.1 && world.z() < 1.45) return true;
    }
  }
  return false;
}

mapping::PoseErrors midSweepErrors(const mapping::LocalMap& map, const sim::SimulatedCase& c) {
  std::vector<Eigen::Isometry3d> estimate, truth;
  for (std::size_t k = 0; k < c.clouds.size(); ++k) {
    const sim::SweepPose& s = c.trajectory[k];
    estimate.push_back(map.trajectory[k].T_map_lidar);
    truth.push_back(s.T_ref_lidar_start * expSE3(0.5 * logSE3(s.T_ref_lidar_start.inverse() * s.T_ref_lidar_end)));
  }
  return mapping::poseErrors(estimate, truth);
}

}  // namespace raves::test
