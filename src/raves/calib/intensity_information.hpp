#pragma once
// The mutual information of LiDAR intensity and image grey at the pixels the points project to (Pandey et al.
// 2012): a second judge of a pose, independent of edges. Where the edges of a dense cloud are many but weak, it
// tells right poses from wrong ones by far (on three simulated local maps the truth scored 1.5-7 times what the
// wrong poses the edges preferred did). Its plain estimate grows as fewer points are seen (maximised from 10 deg
// off on real KITTI sweeps, it ran to poses showing a few points, at eight to nine times the truth's score), so the
// small-sample bias is taken off and too few points give no score.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

class IntensityInformation {
 public:
  static constexpr int kBins = 32;  ///< per axis of the joint histogram
  /// Fewer points in view give no score: the histogram would be mostly empty cells.
  static constexpr std::size_t kMinVisiblePoints = 2000;

  /// Scores an even subsample of at most `max_points` of the cloud; the camera must outlive the scorer. A cloud
  /// without intensity, or whose intensity is constant, gives no score.
  IntensityInformation(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                       std::size_t max_points = 200000);

  bool usable() const { return !intensity_bins_.empty(); }

  /// Bits, bias-corrected (Miller-Madow); nothing when unusable or with fewer than kMinVisiblePoints in view.
  std::optional<double> bits(const Eigen::Isometry3d& T_camera_lidar) const;

 private:
  const CameraModel& camera_;
  PointCloud points_;                      // the subsample, positions only
  std::vector<std::uint8_t> intensity_bins_;  // of each point: equal-population bins of the cloud's intensity
  ImageU8 grey_bins_;                      // of each pixel
};

}  // namespace raves
