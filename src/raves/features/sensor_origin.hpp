#pragma once
// Where a spinning LiDAR sits in its cloud's frame. Recordings often hold sweeps already moved into a vehicle
// frame, the sensor metres from the origin; every step that looks from the LiDAR (its intensity image, its ring
// edges, the search's camera centres near it) would then look from the wrong place. Each beam of a spinning
// LiDAR sweeps a cone with its apex at the sensor: the points of one ring share one elevation seen from there
// and no other viewpoint, so the sensor is the apex that fits all rings' cones best.
#include <Eigen/Core>
#include <optional>

#include "raves/core/point_cloud.hpp"

namespace raves {

struct SensorOriginOptions {
  std::size_t max_points = 60000;  ///< an even subsample is fitted
  /// Nearer points are left out: a beam leaves the housing centimetres from the spin axis, which tilts near cones.
  double min_range_m = 3.0;
  /// An apex nearer the origin than this is taken to be at it (the calibration searches camera centres that far).
  double min_offset_m = 0.5;
  double max_offset_m = 10.0;  ///< nor is it looked for farther away
  double grid_radius_m = 3.0;  ///< the coarse grid that gives a second start spans this in each axis
  /// The rings' elevations must scatter about their cones by no more than this (degrees, RMS)...
  double max_scatter_deg = 0.5;
  /// ...and by at most this fraction of their scatter about cones with the apex at the origin.
  double max_scatter_ratio = 0.5;
};

struct SensorOrigin {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< in the cloud's frame
  double scatter_deg = 0.0;            ///< RMS of the ring points' elevations about their cones, from there
  double scatter_at_origin_deg = 0.0;  ///< the same with the apex at the cloud's origin
};

/// The apex of the cones that the cloud's rings (its ring channel, else runs of its scan order) fit best, least
/// squares in elevation, searched from the origin. Nothing with too few points of rings.
std::optional<SensorOrigin> fitSpinningOrigin(const PointCloud& cloud, const SensorOriginOptions& options = {});

/// The spinning LiDAR's position when the cloud clearly has one away from its origin (the fit meets the options'
/// bounds); nothing when it sits at the origin or the cloud has no such ring structure (solid-state LiDARs,
/// local maps, accumulations).
std::optional<Eigen::Vector3d> offsetSpinningOrigin(const PointCloud& cloud, const SensorOriginOptions& options = {});

}  // namespace raves
