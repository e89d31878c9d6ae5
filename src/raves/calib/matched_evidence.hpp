#pragma once
// The matching route's part in the pipeline (paper III-B): first-estimate candidates solved from 2D-3D matches
// between the LiDAR intensity image and the camera image, and, once a pose is verified, the matches it agrees
// with and those guided by it as intensity point factors. Only dense clouds render photo-like intensity images;
// on single spinning sweeps the matchers found next to no correct matches (measured), so both are skipped there.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "raves/calib/optimiser.hpp"
#include "raves/calib/rotation_search.hpp"
#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"
#include "raves/matching/guided_matching.hpp"
#include "raves/matching/match_route.hpp"

namespace raves {

struct MatchedEvidence {
  std::vector<RotationCandidate> candidates;  ///< the route's poses, most inliers first (scores unset)
  std::vector<LiftedMatch> matches;           ///< every lifted match
  std::string skipped_because;                ///< why the route did not run (empty when it ran)
};

/// Points per occupied 1 x 1 degree cell of viewing direction: about 10-15 for one spinning sweep, 90 for two
/// seconds of a Livox Avia.
double angularDensity(const PointCloud& cloud);

/// The angular density from which a cloud renders a photo-like intensity image.
constexpr double kPhotoLikeDensity = 40.0;

/// Runs the route when the cloud is at least `min_density` points per square degree (see angularDensity).
MatchedEvidence matchedEvidence(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                                const Matcher& matcher, double min_density = kPhotoLikeDensity);

/// The pose PnP finds on matches that follow a verified pose (guided_matching.hpp), and those matches as
/// intensity point factors (each with its pair's index).
struct GuidedEvidence {
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();
  FactorSet points;
  int rounds = 0;
};

/// Runs guided matching from `T_camera_lidar` when every pair's cloud is photo-like (see kPhotoLikeDensity);
/// nothing on sparser clouds, or when no pose was confirmed.
std::optional<GuidedEvidence> guidedEvidence(const std::vector<GuidedPair>& pairs, const CameraModel& camera,
                                             const Eigen::Isometry3d& T_camera_lidar);

/// The matches that `T_camera_lidar` projects within `max_px` of their image pixel, as intensity point factors
/// of pair `pair`.
FactorSet agreeingPointFactors(const std::vector<LiftedMatch>& matches, const CameraModel& camera,
                               const Eigen::Isometry3d& T_camera_lidar, double max_px, int pair = 0);

}  // namespace raves
