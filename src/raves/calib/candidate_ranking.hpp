#pragma once
// How verified candidates are ranked, and when the winner stands apart, by two judges: the alignment of held-out
// LiDAR edges with image edges and, where the clouds have intensity, the mutual information of intensity and grey
// (intensity_information.hpp). Poses closer in rotation than `distinct_deg` are one basin, less or more converged.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace raves {

struct JudgedPose {
  Eigen::Matrix3d R_camera_lidar = Eigen::Matrix3d::Identity();
  double edge_score = 0.0;
  double information = 0.0;  ///< bits; unused unless the ranking is informed
};

struct RankingOptions {
  bool informed = false;  ///< whether every pose has an information score
  double distinct_deg = 12.0;  ///< as the rotation search separates its peaks
  /// The information counts only for poses whose edges align at least this fraction as well as the best's: on
  /// dense simulated scans it was high at some poses far off (a semi-structured scene's pose 177 deg off, with
  /// 0.37 of the best edge score, won on it).
  double comparable_edges = 0.5;
  double min_edge_margin = 2.0;         ///< a winner by the edges aligns this many times better than the runner-up
  double min_information_margin = 1.5;  ///< a winner by the information has this many times the runner-up's
};

/// Indices of `poses`, best first. Each judge's score counts relative to the best pose's (comparable poses only for
/// the information); within the winner's basin the edges alone pick, since the information differs there by noise.
/// On 18 dense simulated scans (seeds 7200-7211, 7300-7305) the order was right wherever the edges' alone was, and
/// on one more; on local maps of spinning LiDARs the edges preferred poses 140-180 deg off, with two thirds or less
/// of a right pose's information, to right poses with 0.66-0.81 of their edge score.
std::vector<std::size_t> rankJudgedPoses(const std::vector<JudgedPose>& poses, const RankingOptions& options);

struct Distinctness {
  double runner_up_edge_score = 0.0;    ///< the best distinct pose's by the edges (0 when there is none)
  double runner_up_angle_deg = 0.0;     ///< its rotation from the winner's
  double runner_up_information = 0.0;   ///< the best distinct pose's by the information
  bool distinct = false;       ///< one judge prefers the winner clearly to every distinct pose
  bool contradicted = false;   ///< the edges prefer a distinct pose clearly
};

/// Whether `winner` stands apart from the poses of other basins. Either judge may set it apart (right poses of
/// simulated local maps had 1.4-3.2 times the information of the distinct runner-up); the edges may veto it, the
/// information not: on dense scans it is the weaker judge (in a room, 0.94 bits at a pose 94 deg off, 0.58 at the
/// right one).
Distinctness judgeDistinctness(const JudgedPose& winner, const std::vector<JudgedPose>& others,
                               const RankingOptions& options);

/// The poses of `others` that keep `winner` from standing apart by the edges: of other basins, aligning more than
/// 1 / min_edge_margin times as well. One index per basin, its best by the edges; best first.
std::vector<std::size_t> edgeRivals(const JudgedPose& winner, const std::vector<JudgedPose>& others,
                                    const RankingOptions& options);

}  // namespace raves
