#pragma once
// Quality scores of an extrinsic that need no target and no ground truth, to compare calibrations of one pair:
// - edge alignment: how close projected LiDAR edges (plane intersections, range jumps) fall to image edges,
//   beyond what chance gives (the mean over the image is subtracted, so textured images do not score high);
// - mutual information of projected LiDAR intensity and image grey (Pandey et al. 2012), when the cloud has
//   intensity (calib/intensity_information.hpp).
// Both are larger for better extrinsics; their absolute values depend on the scene, so compare runs on the
// same data only.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

struct TargetlessScore {
  double edge_alignment = 0.0;  ///< in [-1, 1]: mean edge proximity at the projected LiDAR edges minus chance
  std::size_t edge_points_visible = 0;
  std::optional<double> mutual_information_bits;  ///< absent without intensity or with too few points in view
};

class TargetlessScorer {
 public:
  /// Extracts the LiDAR and image edges once; the cloud and camera must outlive the scorer.
  TargetlessScorer(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera);
  ~TargetlessScorer();
  TargetlessScore score(const Eigen::Isometry3d& T_camera_lidar) const;

 private:
  struct Data;
  std::unique_ptr<Data> data_;
};

}  // namespace raves
