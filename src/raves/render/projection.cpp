#include "raves/render/projection.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace raves {

ProjectedCloud projectCloud(const PointCloud& cloud, const CameraModel& camera, const Eigen::Isometry3d& T_camera_lidar,
                            double min_range, double max_range) {
  const std::size_t n = cloud.size();
  ProjectedCloud out;
  out.pixel.resize(n);
  out.range.assign(n, 0.0f);
  const Eigen::Matrix3d R = T_camera_lidar.linear();
  const Eigen::Vector3d t = T_camera_lidar.translation();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192), [&](const tbb::blocked_range<std::size_t>& block) {
    for (std::size_t i = block.begin(); i != block.end(); ++i) {
      const Eigen::Vector3d p = R * cloud.points[i].cast<double>() + t;
      const double range = p.norm();
      if (!(range >= min_range && range <= max_range)) continue;
      const auto px = camera.project(p);
      if (!px) continue;
      // The nearest pixel centre must exist: the image covers [-0.5, size - 0.5) around integer centres.
      // Checked in float, the precision the position is kept in.
      const Eigen::Vector2f pf = px->cast<float>();
      if (!(pf.x() >= -0.5f && pf.y() >= -0.5f && pf.x() < camera.width() - 0.5f && pf.y() < camera.height() - 0.5f))
        continue;
      out.pixel[i] = pf;
      out.range[i] = float(range);
    }
  });
  return out;
}

}  // namespace raves
