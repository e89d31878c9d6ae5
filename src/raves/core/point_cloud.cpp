#include "raves/core/point_cloud.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace raves {

void PointCloud::resize(std::size_t n, Channels with) {
  points.resize(n, Eigen::Vector3f::Zero());
  intensity.resize(with.intensity ? n : 0, 0.f);
  ring.resize(with.ring ? n : 0, 0);
  time.resize(with.time ? n : 0, 0.0);
}

void PointCloud::append(const PointCloud& other) {
  const bool wasEmpty = points.empty();
  auto merge = [&](auto& mine, const auto& theirs) {
    if (wasEmpty) {
      mine = theirs;
    } else if (!mine.empty() && !theirs.empty()) {
      mine.insert(mine.end(), theirs.begin(), theirs.end());
    } else {
      mine.clear();
    }
  };
  merge(intensity, other.intensity);
  merge(ring, other.ring);
  merge(time, other.time);
  points.insert(points.end(), other.points.begin(), other.points.end());
}

PointCloud PointCloud::select(const std::vector<std::size_t>& indices) const {
  PointCloud out;
  out.points.reserve(indices.size());
  for (std::size_t i : indices) out.points.push_back(points[i]);
  auto pick = [&](auto& dst, const auto& src) {
    if (src.empty()) return;
    dst.reserve(indices.size());
    for (std::size_t i : indices) dst.push_back(src[i]);
  };
  pick(out.intensity, intensity);
  pick(out.ring, ring);
  pick(out.time, time);
  return out;
}

void PointCloud::checkConsistent() const {
  auto check = [&](std::size_t n, const char* name) {
    if (n != 0 && n != points.size())
      throw std::logic_error(std::string("point cloud channel '") + name + "' has " + std::to_string(n) +
                             " values for " + std::to_string(points.size()) + " points");
  };
  check(intensity.size(), "intensity");
  check(ring.size(), "ring");
  check(time.size(), "time");
}

void translate(PointCloud& cloud, const Eigen::Vector3d& offset) {
  const Eigen::Vector3f by = offset.cast<float>();
  for (Eigen::Vector3f& p : cloud.points) p += by;
}

std::size_t removeNonFinite(PointCloud& cloud) {
  std::vector<std::size_t> keep;
  keep.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    bool ok = cloud.points[i].allFinite();
    if (ok && cloud.hasIntensity()) ok = std::isfinite(cloud.intensity[i]);
    if (ok && cloud.hasTime()) ok = std::isfinite(cloud.time[i]);
    if (ok) keep.push_back(i);
  }
  const std::size_t dropped = cloud.size() - keep.size();
  if (dropped > 0) cloud = cloud.select(keep);
  return dropped;
}

std::pair<Eigen::Vector3f, Eigen::Vector3f> bounds(const PointCloud& cloud) {
  if (cloud.empty()) return {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  Eigen::Vector3f lo = cloud.points.front(), hi = lo;
  for (const auto& p : cloud.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

}  // namespace raves
