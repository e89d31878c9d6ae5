#pragma once
// Matches that follow a pose. The cloud's intensity rendered through the camera itself, from a candidate pose,
// looks like the photo displaced by the pose's error: patches of its gradient are found again in the photo's
// gradient by normalised cross-correlation within a small window, with no invariant descriptor to confuse
// texture; each peak is located between pixels, and the point lifted from the patch moves with it. PnP on those
// matches moves the pose, a rendering from there is matched in a smaller window, and so on.
// On dense simulated scans whose verified pose was 0.5-1.6 deg and 12-50 cm off, 40-85 % of the first round's
// matches were right (of the descriptor matcher's, 0-35 %), enough for PnP to find the translation the edges
// leave loose.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"
#include "raves/matching/match_route.hpp"

namespace raves {

struct GuidedMatchingOptions {
  int max_image_width = 1280;  ///< matched at most this wide; the radii below are in these pixels
  /// Larger clouds are rendered from an even subsample of this many points: a few per working pixel already
  /// fill the rendering, and five renderings of ten million points took longer than the rest of the pipeline.
  std::size_t max_points = 600000;
  /// Patches of 2 r + 1 pixels, one per square cell: of 2 r in the wide rounds, of `narrow_cell_px` in the rounds
  /// that search at most `narrow_round_px` away, where neighbouring patches then overlap and give 2.5 to 5
  /// times the matches to pin the pose (dense simulated scans with no guess: 16 of 18 right instead of 15, the
  /// median 1.4 cm off instead of 1.7; held out the same 8 of 12, 7 accepted instead of 6). In the wide rounds such
  /// patches add ambiguous matches: with them there too, a held-out room ended 3.1 deg off instead of 0.06.
  int patch_radius_px = 15;
  int narrow_cell_px = 15;
  int narrow_round_px = 30;
  /// One round each: render, match, PnP. The first, widest, reaches poses the search left a few degrees and
  /// decimetres off (dense simulated scans with no guess: 15 of 18 right instead of 14 with 40 px the widest,
  /// 7 of 12 held out instead of 6, none accepted wrong).
  std::vector<int> search_radii_px = {80, 40, 30, 20, 15, 15};
  double min_correlation = 0.5;
  double max_second_peak = 0.85;  ///< a patch matching this well (of its best) elsewhere is ambiguous
  double inlier_px = 3.0;         ///< PnP's inlier threshold
  int min_inliers = 10;
  /// A round that would turn the pose farther or move the camera centre farther is rejected: its matches have
  /// gone wrong (the widest window reaches about 5 deg). A verified pose may have its centre up to a metre off
  /// (the edges of a far scene let it slide); on a local map verified 66 cm off, the first round's PnP (39 of 59
  /// matches agreeing) moved it 66 cm, and the calibration ended 1.3 cm off (0.6 m allowed no move at all).
  double max_rotation_step_deg = 5.0;
  double max_centre_step_m = 1.0;
};

/// One (cloud, image) pair of a rig; the pairs share the camera and the extrinsic.
struct GuidedPair {
  const PointCloud* cloud;
  const ImageU8* image;  ///< grey, BGR or BGRA, of the camera's size
};

struct GuidedPose {
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();
  /// The last round's, pixels in the full-resolution image, `view` = pair index, `point_index` into its cloud.
  std::vector<LiftedMatch> inliers;
  int rounds = 0;                    ///< rounds that moved the pose
};

/// PnP's inlier threshold in the pixels of `camera` (the options give it at the matching width).
double guidedInlierPx(const CameraModel& camera, const GuidedMatchingOptions& options = {});

/// The pose after the rounds, or nothing unless a second round, matching the rendering from the first round's
/// pose, confirmed it (on a semi-structured scene a single round of 11 matches moved the camera centre from 5 to
/// 14 cm off the truth, and no second round followed it).
std::optional<GuidedPose> guidedPose(const std::vector<GuidedPair>& pairs, const CameraModel& camera,
                                     const Eigen::Isometry3d& start, const GuidedMatchingOptions& options = {});

}  // namespace raves
