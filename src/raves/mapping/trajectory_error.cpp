#include "raves/mapping/trajectory_error.hpp"

#include <algorithm>
#include <stdexcept>

#include "raves/core/transform.hpp"

namespace raves::mapping {

double PoseErrors::maxTranslation() const {
  return translation_m.empty() ? 0.0 : *std::max_element(translation_m.begin(), translation_m.end());
}

double PoseErrors::maxRotation() const {
  return rotation_deg.empty() ? 0.0 : *std::max_element(rotation_deg.begin(), rotation_deg.end());
}

PoseErrors poseErrors(const std::vector<Eigen::Isometry3d>& estimate, const std::vector<Eigen::Isometry3d>& reference) {
  if (estimate.size() != reference.size()) throw std::logic_error("poseErrors: trajectories of different lengths");
  PoseErrors e;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const Eigen::Isometry3d d = estimate[i].inverse() * reference[i];
    e.translation_m.push_back(d.translation().norm());
    e.rotation_deg.push_back(rotationAngleDeg(d.rotation()));
  }
  return e;
}

}  // namespace raves::mapping
