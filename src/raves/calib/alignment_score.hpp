#pragma once
// How well LiDAR edge points, projected with a candidate extrinsic, fall on image edges of the same
// orientation, better than chance. The image edges are blurred into proximity maps, one per orientation bin,
// and each map has its local mean subtracted: a point landing in densely textured areas (foliage, gravel),
// where any pose would find an edge nearby, scores about zero, and only alignment beyond chance counts.
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"

namespace raves {

struct ImageEdges;

/// 3D edge points (LiDAR frame) with unit directions (zero where unknown).
struct EdgeCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> directions;
  std::size_t size() const { return points.size(); }
};

/// Every n-th point so that at most `max_points` remain (deterministic).
EdgeCloud subsampled(const EdgeCloud& edges, std::size_t max_points);

class AlignmentScorer {
 public:
  /// Maps at `scale` times the camera's resolution, with a proximity blur of `sigma_px` map pixels.
  AlignmentScorer(const ImageEdges& edges, const CameraModel& camera, double scale, double sigma_px);

  /// Mean chance-corrected proximity over all edge points (points out of view count zero), in [-1, 1].
  double score(const EdgeCloud& edges, const Eigen::Isometry3d& T_camera_lidar) const;
  /// The same sum over `edges`, divided by `point_count`: with the points that may image (mayImage) and the count
  /// of all, exactly the score of all.
  double score(const EdgeCloud& edges, const Eigen::Isometry3d& T_camera_lidar, std::size_t point_count) const;
  /// The points that may image in a camera at `centre` (LiDAR frame) whose optical axis is `axis` (unit, LiDAR
  /// frame), whatever its roll about that axis: those within a cone a degree wider than the one the image sees.
  /// Rotations that share an optical axis (a grid's rolls) score them instead of every point.
  EdgeCloud mayImage(const EdgeCloud& edges, const Eigen::Vector3d& axis, const Eigen::Vector3d& centre) const;
  /// The scores of `rotations` (T_camera_lidar's, sharing one optical axis: a grid's rolls about it) from the
  /// camera centre `centre` (LiDAR frame), as score(in_view, T, point_count) gives each. Through a fisheye, whose
  /// projection turns on the angle off the axis (a quarter of the search's time in its arctangent), that angle's
  /// part is found once per point for all the rolls.
  std::vector<double> scoreRolls(const EdgeCloud& in_view, std::span<const Eigen::Matrix3d> rotations,
                                 const Eigen::Vector3d& centre, std::size_t point_count) const;
  /// How sharply the score peaks at T: the score at T less the mean score at rotations `offset_deg` away
  /// (about each camera axis, both ways), over the score at T. Near 1 for a true alignment, which is lost a
  /// degree away; near 0 for a pose that only sits on texture, where any nearby pose scores as well.
  double peakContrast(const EdgeCloud& edges, const Eigen::Isometry3d& T_camera_lidar, double offset_deg = 1.0) const;
  /// Fraction of the edge points that project into the image.
  double visibleFraction(const EdgeCloud& edges, const Eigen::Isometry3d& T_camera_lidar) const;

  const CameraModel& camera() const { return *camera_; }

 private:
  static constexpr int kBins = 6;  // 30 degrees of line orientation each
  /// Whether a camera-frame point lies outside the cone the image can see (tested before projecting: most of a
  /// spinning sweep does).
  bool outsideView(const Eigen::Vector3f& p) const { return p.z() < min_cos_in_view_ * p.norm(); }
  /// The orientation bin of an image direction, floor(angle in [0, pi) / bin width), found from the boundaries it
  /// lies past, without an arctangent (a tenth of the search's time on a sweep).
  int directionBin(Eigen::Vector2d dir) const;
  /// The sum score() divides, through `camera` (this scorer's, as its own type where it is known).
  template <class Camera>
  double scoreSum(const Camera& camera, const EdgeCloud& edges, const Eigen::Isometry3d& T_camera_lidar) const;
  /// One point's share of the sum, from its pixel; `step_pixel()` gives the pixel of a small step along its
  /// direction (asked only for a point with one that lands in a map).
  template <class StepPixel>
  double pointSum(const std::optional<Eigen::Vector2d>& pixel, bool directed, StepPixel step_pixel) const;
  std::vector<double> fisheyeRolls(const FisheyeCamera& camera, const EdgeCloud& in_view,
                                   std::span<const Eigen::Matrix3d> rotations, const Eigen::Vector3d& centre,
                                   std::size_t point_count) const;

  std::unique_ptr<CameraModel> camera_;
  float min_cos_in_view_ = -1.0f;  // cosine of the widest angle off the optical axis that images
  float min_cos_may_image_ = -1.0f;  // of that angle and a degree more
  std::vector<ImageF> oriented_;  // kBins maps, indexed by line-direction bin
  ImageF any_;                    // for points without a direction
  std::array<Eigen::Vector2d, kBins - 1> bin_boundaries_;  // unit vectors at k pi / kBins, the bins' boundaries
};

/// One (cloud, image) pair's share of a score over several pairs of one rig: its edge points and the scorer of
/// its image.
struct ScoredEdges {
  const EdgeCloud* edges;
  const AlignmentScorer* scorer;
};

/// The scorer's measures over the points of all pairs together: each pair's weighed by its share of the points
/// (one pair: exactly its own).
double combinedScore(const std::vector<ScoredEdges>& pairs, const Eigen::Isometry3d& T_camera_lidar);
double combinedVisibleFraction(const std::vector<ScoredEdges>& pairs, const Eigen::Isometry3d& T_camera_lidar);
double combinedPeakContrast(const std::vector<ScoredEdges>& pairs, const Eigen::Isometry3d& T_camera_lidar);

}  // namespace raves
