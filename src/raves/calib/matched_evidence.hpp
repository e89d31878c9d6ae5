#pragma once
// The matching route's part in the pipeline (paper III-B): first-estimate candidates solved from 2D-3D matches
// between the LiDAR intensity image and the camera image, and, once a pose is verified, the matches it agrees
// with and those guided by it as intensity point factors. Only dense clouds render photo-like intensity images;
// on single spinning sweeps the matchers found next to no correct matches (measured), so the route is skipped
// below photo-like density, and guided matching, which needs no descriptor, is matched narrower there.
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

/// Runs the route when the cloud is at least `min_density` points per square degree (see angularDensity), and
/// again at half the width where it found no candidate; the matches of both are kept.
MatchedEvidence matchedEvidence(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                                const Matcher& matcher, double min_density = kPhotoLikeDensity);

/// The pose PnP finds on matches that follow a verified pose (guided_matching.hpp), and those matches as
/// intensity point factors (each with its pair's index).
struct GuidedEvidence {
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();
  FactorSet points;
  int rounds = 0;
  double inlier_px = 0.0;  ///< PnP's inlier threshold, full-resolution pixels: how precise the matches are
  bool narrowed = false;   ///< matched narrower than photo-like clouds are, its matches fewer and less sure
};

/// Guided matching needs at least this angular density: one sweep of a 64-beam LiDAR gives about 13, of a
/// 128-beam one spread over 45 degrees 7, of a 16-beam one 2, whose rings no rendering fills in between.
constexpr double kMinGuidedDensity = 10.0;

/// Guided matching's options for a cloud of `density`. Below photo-like, the rendering and the photo are matched
/// at a width in proportion to the density (a 16-beam local map of 20 points per square degree at 640 px instead
/// of 1280): the rendering's splats close up, and the windows reach twice as far. On 11 such simulated maps, at
/// 640 px one verified 5.2 deg / 95 cm off ended 0.06 deg off; at 905 px (the photo-like points per pixel) it was
/// not reached, and one 0.98 deg off was accepted 1.9 deg off.
GuidedMatchingOptions guidedMatchingFor(double density);

/// Runs guided matching from `T_camera_lidar` on every pair, at the sparsest cloud's options (guidedMatchingFor);
/// nothing when a cloud is sparser than kMinGuidedDensity, or when no pose was confirmed.
std::optional<GuidedEvidence> guidedEvidence(const std::vector<GuidedPair>& pairs, const CameraModel& camera,
                                             const Eigen::Isometry3d& T_camera_lidar);

/// The matches that `T_camera_lidar` projects within `max_px` of their image pixel, as intensity point factors
/// of pair `pair`.
FactorSet agreeingPointFactors(const std::vector<LiftedMatch>& matches, const CameraModel& camera,
                               const Eigen::Isometry3d& T_camera_lidar, double max_px, int pair = 0);

}  // namespace raves
