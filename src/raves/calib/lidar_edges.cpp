#include "raves/calib/lidar_edges.hpp"

#include <cmath>
#include <map>
#include <numbers>

namespace raves {

// Interim extractor: a range image by elevation bins, and range jumps along each row.
EdgeCloud extractLidarEdges(const PointCloud& cloud) {
  const double elevation_step = 0.35 * std::numbers::pi / 180, azimuth_step = 0.2 * std::numbers::pi / 180;
  const int cols = int(2 * std::numbers::pi / azimuth_step) + 1;
  std::map<int, std::vector<std::int64_t>> rows;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    const double elevation = std::atan2(p.z(), std::hypot(p.x(), p.y()));
    const int row = int(std::floor(elevation / elevation_step));
    auto& r = rows[row];
    if (r.empty()) r.assign(cols, -1);
    const int col = int((std::atan2(p.y(), p.x()) + std::numbers::pi) / azimuth_step) % cols;
    r[col] = std::int64_t(i);
  }
  EdgeCloud edges;
  for (const auto& [row, cells] : rows) {
    std::int64_t previous = -1;
    for (int c = 0; c < cols; ++c) {
      if (cells[c] < 0) continue;
      if (previous >= 0) {
        const auto& a = cloud.points[previous];
        const auto& b = cloud.points[cells[c]];
        const float ra = a.norm(), rb = b.norm();
        if (std::abs(ra - rb) > 0.3f + 0.1f * std::min(ra, rb)) {
          edges.points.push_back(ra < rb ? a : b);
          edges.directions.push_back(Eigen::Vector3f::Zero());
        }
      }
      previous = cells[c];
    }
  }
  return edges;
}

}  // namespace raves
