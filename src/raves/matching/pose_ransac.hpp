#pragma once
// Robust pose from 2D-3D matches expressed as camera bearings, so every camera model (pinhole, fisheye,
// equirectangular) is handled alike: the image side of a match is its unit bearing (CameraModel::unproject).
// Two solvers: the full pose by RANSAC + PnP, and the rotation alone by RANSAC over two-point Kabsch alignments of
// bearings, which is better conditioned when camera and LiDAR sit close together relative to the scene depth.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

namespace raves {

struct BearingCorrespondence {
  Eigen::Vector3d p_lidar = Eigen::Vector3d::Zero();         ///< the LiDAR point (LiDAR frame, metres)
  Eigen::Vector3d bearing_camera = Eigen::Vector3d::UnitZ(); ///< unit bearing of the matched pixel (camera frame)
};

struct PoseRansacOptions {
  int iterations = 2000;
  /// A match is an inlier when the angle between its bearing and the direction of T p_lidar is below this.
  double inlier_angle_deg = 0.7;
  int min_inliers = 6;  ///< fewer and no hypothesis is returned
  std::uint64_t seed = 1;
  /// PnP works on normalised image coordinates, so it only uses bearings within this angle of the optical axis.
  double pnp_max_off_axis_deg = 75.0;
};

struct PoseHypothesis {
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();
  std::vector<int> inliers;        ///< indices into the correspondences, ascending
  bool translation_estimated = false;  ///< false: rotation only, translation left at zero
};

/// Angle in radians between `bearing` and the direction of `T p` (pi when T p is at the origin).
double bearingError(const BearingCorrespondence& c, const Eigen::Isometry3d& T_camera_lidar);

/// The indices whose bearingError is below `max_angle_rad`.
std::vector<int> bearingInliers(const std::vector<BearingCorrespondence>& correspondences,
                                const Eigen::Isometry3d& T_camera_lidar, double max_angle_rad);

/// Least-squares rotation R with to_i ~ R from_i (Kabsch / Horn on unit vectors); needs two non-parallel pairs.
Eigen::Matrix3d alignDirections(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to);

/// Rotation-only RANSAC: minimal samples of two matches (LiDAR directions from the LiDAR origin against camera
/// bearings), the best consensus re-fitted on its inliers. Translation is zero.
std::optional<PoseHypothesis> ransacRotation(const std::vector<BearingCorrespondence>& correspondences,
                                             const PoseRansacOptions& options = {});

/// Full-pose RANSAC + PnP (OpenCV's, on normalised coordinates), refined by Levenberg-Marquardt on its inliers.
std::optional<PoseHypothesis> ransacPnP(const std::vector<BearingCorrespondence>& correspondences,
                                        const PoseRansacOptions& options = {});

/// Adds the translation to a pose: alternately takes the inliers of the current pose and refines the full pose on
/// them (Levenberg-Marquardt PnP starting at `initial`). Nothing when too few inliers remain.
std::optional<PoseHypothesis> refinePose(const std::vector<BearingCorrespondence>& correspondences,
                                         const Eigen::Isometry3d& initial, const PoseRansacOptions& options = {});

}  // namespace raves
