#pragma once
// A LiDAR point cloud as parallel arrays: positions always, the other channels only when the source has them.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace raves {

struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<float> intensity;  ///< empty when the source has no intensity; otherwise one per point
  std::vector<std::uint16_t> ring;  ///< laser (beam) index, empty when unknown
  std::vector<double> time;  ///< per-point time in seconds (relative to the sweep), empty when unknown

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool hasIntensity() const { return !intensity.empty(); }
  bool hasRing() const { return !ring.empty(); }
  bool hasTime() const { return !time.empty(); }

  /// Which optional channels the cloud carries.
  struct Channels {
    bool intensity = false, ring = false, time = false;
  };
  Channels channels() const { return {hasIntensity(), hasRing(), hasTime()}; }
  /// Sizes positions and the chosen channels to n points (new values zero).
  void resize(std::size_t n, Channels with);
  /// Append another cloud; a channel survives only when both clouds carry it (or this one is empty).
  void append(const PointCloud& other);
  /// The points at the given indices, with all channels.
  PointCloud select(const std::vector<std::size_t>& indices) const;
  /// Throws std::logic_error when a channel's length differs from the number of points.
  void checkConsistent() const;
};

/// Drops points with a non-finite coordinate or channel value; returns how many were dropped.
std::size_t removeNonFinite(PointCloud& cloud);

/// Moves every point by `offset` (e.g. from a vehicle's frame to its LiDAR's).
void translate(PointCloud& cloud, const Eigen::Vector3d& offset);

/// Axis-aligned bounds of the positions (min, max); zeros for an empty cloud.
std::pair<Eigen::Vector3f, Eigen::Vector3f> bounds(const PointCloud& cloud);

}  // namespace raves
