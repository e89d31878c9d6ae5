#include "raves/io/cloud_columns.hpp"

#include <charconv>

namespace raves::io_detail {

std::vector<OutColumn> cloudColumns(const PointCloud& c, bool with_ring_and_time) {
  const ScalarType f4{ScalarType::Float, 4};
  std::vector<OutColumn> columns;
  for (int axis = 0; axis < 3; ++axis)
    columns.push_back({std::string(1, char('x' + axis)), f4, [&c, axis](std::size_t i) { return c.points[i][axis]; }});
  if (c.hasIntensity()) columns.push_back({"intensity", f4, [&c](std::size_t i) { return c.intensity[i]; }});
  if (with_ring_and_time && c.hasRing())
    columns.push_back({"ring", {ScalarType::Unsigned, 2}, [&c](std::size_t i) { return c.ring[i]; }});
  if (with_ring_and_time && c.hasTime())
    columns.push_back({"time", {ScalarType::Float, 8}, [&c](std::size_t i) { return c.time[i]; }});
  return columns;
}

std::string packRecords(const std::vector<OutColumn>& columns, std::size_t points) {
  std::size_t record = 0;
  for (const auto& col : columns) record += std::size_t(col.type.size);
  std::string bytes(record * points, '\0');
  char* p = bytes.data();
  for (std::size_t i = 0; i < points; ++i)
    for (const auto& col : columns) {
      col.type.encode(col.value(i), p);
      p += col.type.size;
    }
  return bytes;
}

void appendText(std::string& out, const OutColumn& column, std::size_t i) {
  char buffer[64];
  const double v = column.value(i);
  std::to_chars_result r;
  if (column.type.isInteger()) r = std::to_chars(buffer, buffer + sizeof buffer, static_cast<long long>(v));
  else if (column.type.size == 4) r = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(v));
  else r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, r.ptr);
}

}  // namespace raves::io_detail
