#pragma once
// The targetless calibration pipeline: pre-processing, a first estimate with no prior (or around a rough one),
// multi-type feature refinement with distribution weights, uncertainty and an honest status; from one
// (cloud, image) pair or several of one rig.
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "raves/calib/factors.hpp"
#include "raves/core/calibration_result.hpp"
#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/core/point_cloud.hpp"
#include "raves/matching/matcher.hpp"

namespace raves {

struct CalibrationOptions {
  /// A rough guess (e.g. from CAD); trusted to within `initial_radius_deg` of rotation and `initial_trust_m` of
  /// camera centre, no more: the search looks that far around it and an answer beyond is a failure. The defaults
  /// leave a margin over the 20 degrees and 1 m a drawing or a tape measure gives; a calibration re-checked after a
  /// small change may be trusted closer.
  std::optional<Eigen::Isometry3d> initial;
  double initial_radius_deg = 25.0;
  double initial_trust_m = 1.0;
  /// Where the LiDAR sits in the clouds' frame, for clouds stored in another frame (a vehicle's); the search
  /// and the LiDAR's own views look from there and the result stays in the clouds' frame. Unset: found from a
  /// spinning LiDAR's rings (sensor_origin.hpp), else the origin.
  std::optional<Eigen::Vector3d> lidar_position;
  bool distribution_weights = true;  ///< off: the paper's ablation, every feature weighs the same
  double min_range_m = 0.5;
  double max_range_m = 120.0;
  /// Wider images are calibrated downscaled to this width (the result is metric, so unchanged in kind): beyond
  /// it a pixel is finer than the LiDAR's points resolve, and edge detection and association cost grow with it.
  int max_working_width_px = 2048;
  /// The matching route's matcher (its candidates join the search's, its agreeing matches become intensity
  /// point factors); null leaves the matcher-free route alone.
  std::shared_ptr<const Matcher> matcher = makeDefaultMatcher();
  /// On dense clouds, the verified pose is moved by PnP on matches that follow it (guided_matching.hpp), and
  /// those matches join the final refinement as intensity point factors.
  bool guided_matching = true;
  /// Reports progress of the long stages: (stage name, fraction done in [0, 1]).
  std::function<void(const std::string&, double)> progress;
};

/// What the pipeline saw and did, for overlays and the contribution heat map.
struct CalibrationDiagnostics {
  Eigen::Isometry3d T_initial = Eigen::Isometry3d::Identity();  ///< the verified first estimate
  std::vector<Eigen::Vector2d> feature_pixels;                   ///< final features, where they project
  std::vector<FeatureKind> feature_kinds;
  std::vector<int> feature_pairs;                                ///< the (cloud, image) pair of each feature
  std::vector<Eigen::Matrix<double, 6, 1>> contributions;        ///< per feature, paper Eq. 7
  std::vector<double> weights;
};

/// One view of the rig: a cloud (a scan, accumulated scans or a local map) and the image taken with it.
struct CalibrationPair {
  const PointCloud* cloud;
  const ImageU8* image;
};

CalibrationResult calibrate(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                            const CalibrationOptions& options = {}, CalibrationDiagnostics* diagnostics = nullptr);

/// Several pairs of one rig (one camera, one extrinsic), e.g. different scenes or frames of a drive: every pair's
/// search proposes candidates, all pairs verify them, and one refinement fits the factors of all pairs.
CalibrationResult calibrate(const std::vector<CalibrationPair>& pairs, const CameraModel& camera,
                            const CalibrationOptions& options = {}, CalibrationDiagnostics* diagnostics = nullptr);

}  // namespace raves
