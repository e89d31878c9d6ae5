#pragma once
// The paper's matching route to a first estimate (III-B): the cloud rendered into LiDAR intensity images through
// virtual cameras at the LiDAR origin, matched against the camera image, the LiDAR side lifted to 3D through the
// pixel-to-points map, and robust pose solvers on the resulting 2D-3D matches. Candidates come out best first,
// with their inlier matches for use as intensity point factors.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"
#include "raves/matching/matcher.hpp"
#include "raves/matching/pose_ransac.hpp"

namespace raves {

struct MatchRouteOptions {
  /// The camera image is matched at most this wide (the camera model is scaled with it); matches are reported in
  /// the full-resolution image.
  int max_image_width = 1280;
  /// Clouds covering more azimuth than this are rendered through `panorama_views` pinholes around the horizon.
  double panorama_above_deg = 180.0;
  int panorama_views = 6;
  double panorama_view_fov_deg = 90.0;  ///< overlapping neighbours, so a camera view falls whole into one of them
  /// Views are rendered at the camera's angular resolution, so that features have the same scale in both
  /// images, but no larger than this in either direction (px).
  int max_view_size = 2000;
  int splat_radius = 1;       ///< see LidarImageOptions
  int fill_holes_radius = 3;  ///< see LidarImageOptions; a match on a filled pixel takes the nearest real point
  double min_range_m = 0.5;
  /// Rotation-only solver: inlier threshold on the bearing angle (large enough for the parallax of a camera
  /// offset by decimetres from the LiDAR at a few metres), and the threshold every candidate is ranked by.
  double rotation_inlier_deg = 1.5;
  /// Full-pose solvers: inlier threshold in camera pixels (turned into an angle at the image centre).
  double pnp_inlier_px = 6.0;
  int ransac_iterations = 2000;
  int min_inliers = 8;
  double duplicate_deg = 1.0;  ///< candidates closer than this in rotation are one candidate (the better kept)
  std::uint64_t seed = 1;
};

/// A match lifted to 3D: the LiDAR point under the LiDAR-side pixel and the camera-side pixel and bearing.
struct LiftedMatch {
  Eigen::Vector3d p_lidar = Eigen::Vector3d::Zero();
  Eigen::Vector2d q_image = Eigen::Vector2d::Zero();  ///< in the full-resolution camera image
  Eigen::Vector3d bearing_camera = Eigen::Vector3d::UnitZ();
  std::uint32_t point_index = 0;  ///< into the cloud
  int view = 0;                   ///< which rendered view it came from
  float score = 0.0f;
};

struct MatchedCandidate {
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();
  /// "rotation" (two-point bearing RANSAC, translation 0), "rotation+pnp" (the same, then refined with its
  /// translation) or "pnp" (RANSAC + PnP).
  std::string solver;
  int view = -1;  ///< the view whose matches produced it; -1: all views pooled
  bool translation_estimated = false;
  std::vector<LiftedMatch> inliers;  ///< within rotation_inlier_deg of the candidate
};

struct MatchRouteResult {
  std::vector<LiftedMatch> matches;           ///< every lifted match, all views
  std::vector<int> matches_per_view;          ///< the matcher's output per view (before lifting)
  std::vector<MatchedCandidate> candidates;   ///< most inliers first, rotations at least duplicate_deg apart
};

/// Runs the route. `image` is the camera image (grey or BGR) of size camera.width() x camera.height().
/// An empty cloud or image, or one without any matches, gives no candidates. Throws std::invalid_argument when
/// the image size differs from the camera's.
MatchRouteResult runMatchRoute(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                               const Matcher& matcher, const MatchRouteOptions& options = {});

/// The camera image in grey at the size of `working` (a scaled copy of its camera). Throws std::invalid_argument
/// for a channel count other than 1, 3 or 4.
ImageU8 workingGrey(const ImageU8& image, const CameraModel& working);

/// The candidates of runMatchRoute alone.
std::vector<MatchedCandidate> matchCandidates(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                                              const Matcher& matcher, const MatchRouteOptions& options = {});

}  // namespace raves
