#pragma once
// A cloud's channels as typed columns, the shape both writers (PCD, PLY) lay out (internal).
#include <functional>
#include <string>
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/io/scalar_type.hpp"

namespace raves::io_detail {

struct OutColumn {
  std::string name;
  ScalarType type;
  std::function<double(std::size_t)> value;  ///< the value of point i
};

/// x y z (float32), then intensity (float32), ring (uint16) and time (float64) where the cloud has them.
std::vector<OutColumn> cloudColumns(const PointCloud& cloud, bool with_ring_and_time);

/// Fixed-layout records, point after point (PCD binary, PLY binary).
std::string packRecords(const std::vector<OutColumn>& columns, std::size_t points);
/// The value as text that reads back to the same value (shortest round-trip form).
void appendText(std::string& out, const OutColumn& column, std::size_t i);

}  // namespace raves::io_detail
