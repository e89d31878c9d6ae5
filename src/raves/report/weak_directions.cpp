#include "raves/report/weak_directions.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace raves {

namespace {

// Names the camera axis a direction mostly follows (x right, y down, z forward).
std::string axisName(const Eigen::Vector3d& axis, bool rotation) {
  int k;
  axis.cwiseAbs().maxCoeff(&k);
  static const char* kAlong[] = {"sideways (camera x, right)", "vertically (camera y, down)",
                                 "forward (camera z, along the optical axis)"};
  static const char* kAbout[] = {"tilt up/down (about camera x)", "pan left/right (about camera y)",
                                 "roll about the optical axis (camera z)"};
  return rotation ? kAbout[k] : kAlong[k];
}

WeakDirection largest(const Eigen::Matrix3d& block, bool rotation) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(block);
  WeakDirection d;
  d.rotation = rotation;
  d.axis = eig.eigenvectors().col(2);
  const double sd = std::sqrt(std::max(0.0, eig.eigenvalues()[2]));
  d.standard_deviation = rotation ? sd * kRadToDeg : sd;
  d.weak = rotation ? d.standard_deviation > kWeakRotationDeg : d.standard_deviation > kWeakTranslationM;
  char text[512];
  if (rotation)
    std::snprintf(text, sizeof text, "The least certain rotation is a %s, uncertain by %.2f degrees (1 sigma).%s",
                  axisName(d.axis, true).c_str(), d.standard_deviation,
                  d.weak ? " That is weak: add structure with edges in other directions, or more scans." : "");
  else
    std::snprintf(text, sizeof text, "The least certain shift is %s, uncertain by %.1f cm (1 sigma).%s",
                  axisName(d.axis, false).c_str(), 100 * d.standard_deviation,
                  d.weak ? " That is weak: the scene needs structures at several distances and across the whole "
                           "image (a wall-only or distant scene cannot fix the translation)."
                         : "");
  d.description = text;
  return d;
}

}  // namespace

std::vector<WeakDirection> weakestDirections(const Matrix6d& covariance) {
  std::vector<WeakDirection> out{largest(covariance.topLeftCorner<3, 3>(), true),
                                 largest(covariance.bottomRightCorner<3, 3>(), false)};
  // Weak ones first, then the larger relative to its threshold.
  std::sort(out.begin(), out.end(), [](const WeakDirection& a, const WeakDirection& b) {
    const auto ratio = [](const WeakDirection& d) {
      return d.standard_deviation / (d.rotation ? kWeakRotationDeg : kWeakTranslationM);
    };
    return ratio(a) > ratio(b);
  });
  return out;
}

}  // namespace raves
