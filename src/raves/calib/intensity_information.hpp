#pragma once
// The mutual information of LiDAR intensity and image grey at the pixels the points project to (Pandey et al.
// 2012): a second judge of a pose, independent of edges. Where the edges of a dense cloud are many but weak, it
// tells right poses from wrong ones by far (on three simulated local maps the truth scored 1.5-7 times what the
// wrong poses the edges preferred did). Its plain estimate grows as fewer points are seen (maximised from 10 deg
// off on real KITTI sweeps, it ran to poses showing a few points, at eight to nine times the truth's score), so the
// small-sample bias is taken off and too few points give no score. Where the LiDAR is a cone (solid-state), the
// pixels whose rays it got no return along join as one more intensity class, "nothing" (free_space.hpp), weighted
// to the density of the points in view: the photo's sky then informs the score as the LiDAR's sky does.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "raves/calib/free_space.hpp"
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
  /// Adds the grid pixels whose rays are free to the histograms (class kBins of `a`), weighted so that the pixels
  /// with a return would weigh as the `points_in_view`.
  void addRaysWithoutReturn(const Eigen::Isometry3d& T_camera_lidar, double points_in_view, std::vector<double>& joint,
                            std::vector<double>& a, std::vector<double>& b) const;

  const CameraModel& camera_;
  PointCloud points_;                      // the subsample, positions only
  std::vector<std::uint8_t> intensity_bins_;  // of each point: equal-population bins of the cloud's intensity
  ImageU8 grey_bins_;                      // of each pixel
  FreeSpace free_space_;  // only where the information is usable
  std::vector<Eigen::Vector3d> grid_bearings_;  // of an even grid of pixels, where the LiDAR is a cone
  std::vector<std::uint8_t> grid_grey_bins_;
};

}  // namespace raves
