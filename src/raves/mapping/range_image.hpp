#pragma once
// A spherical range image of one scan, seen from its sensor: for each (azimuth, elevation) cell the nearest
// range measured in it. It answers "did this scan see past a point in that direction?", the free-space
// evidence against a point that a moving object left in another scan.
#include <Eigen/Core>
#include <vector>

namespace raves::mapping {

struct RangeImageResolution {
  double azimuth_deg = 0.25;
  double elevation_deg = 0.2;  ///< fine, so a cell holds one beam: neighbouring beams see grazing ground far apart
};

class RangeImage {
 public:
  /// `points` in the sensor frame (the sensor at the origin).
  RangeImage(const std::vector<Eigen::Vector3f>& points, const RangeImageResolution& resolution = {});

  /// Nearest range measured in the cell of direction `p` (sensor frame), or 0 when the scan has no return there.
  float nearestRange(const Eigen::Vector3f& p) const;

 private:
  int cellOf(const Eigen::Vector3f& p) const;  ///< -1 outside the covered elevations
  double azimuth_step_, elevation_step_;
  int columns_ = 0, rows_ = 0, first_row_ = 0;
  std::vector<float> nearest_;
};

}  // namespace raves::mapping
