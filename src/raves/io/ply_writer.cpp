// Binary little-endian PLY: x y z [intensity] [red green blue], the form most viewers open.
#include <stdexcept>

#include "raves/io/cloud_columns.hpp"
#include "raves/io/file_bytes.hpp"
#include "raves/io/point_cloud_io.hpp"

namespace raves {

void writePly(const std::filesystem::path& path, const PointCloud& cloud,
              const std::vector<std::array<std::uint8_t, 3>>* rgb) {
  cloud.checkConsistent();
  if (rgb && rgb->size() != cloud.size())
    throw std::invalid_argument("writePly: " + std::to_string(rgb->size()) + " colours for " +
                                std::to_string(cloud.size()) + " points");
  auto columns = io_detail::cloudColumns(cloud, false);
  if (rgb) {
    const char* names[3] = {"red", "green", "blue"};
    for (int k = 0; k < 3; ++k)
      columns.push_back({names[k], {io_detail::ScalarType::Unsigned, 1}, [rgb, k](std::size_t i) { return (*rgb)[i][k]; }});
  }
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment raves-calib\nelement vertex " +
                    std::to_string(cloud.size()) + "\n";
  for (const auto& col : columns) out += std::string("property ") + (col.type.size == 1 ? "uchar " : "float ") + col.name + "\n";
  out += "end_header\n";
  io_detail::writeFileBytes(path, out + io_detail::packRecords(columns, cloud.size()));
}

}  // namespace raves
