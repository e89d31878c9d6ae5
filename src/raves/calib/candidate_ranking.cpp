#include "raves/calib/candidate_ranking.hpp"

#include <algorithm>
#include <numeric>

#include "raves/core/transform.hpp"

namespace raves {

namespace {

double angleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return rotationAngleDeg(a * b.transpose()); }

}  // namespace

std::vector<std::size_t> rankJudgedPoses(const std::vector<JudgedPose>& poses, const RankingOptions& options) {
  std::vector<std::size_t> order(poses.size());
  std::iota(order.begin(), order.end(), 0);
  if (poses.empty()) return order;
  double top_score = 1e-9, top_information = 1e-9;
  for (const JudgedPose& p : poses) top_score = std::max(top_score, p.edge_score);
  auto comparable = [&](const JudgedPose& p) {
    return options.informed && p.edge_score >= options.comparable_edges * top_score;
  };
  for (const JudgedPose& p : poses)
    if (comparable(p)) top_information = std::max(top_information, p.information);
  std::vector<double> rank(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    rank[i] = poses[i].edge_score / top_score + (comparable(poses[i]) ? poses[i].information / top_information : 0.0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rank[a] > rank[b]; });
  const Eigen::Matrix3d winner = poses[order.front()].R_camera_lidar;
  const auto basin_end = std::stable_partition(order.begin(), order.end(), [&](std::size_t i) {
    return angleDeg(poses[i].R_camera_lidar, winner) <= options.distinct_deg;
  });
  std::stable_sort(order.begin(), basin_end,
                   [&](std::size_t a, std::size_t b) { return poses[a].edge_score > poses[b].edge_score; });
  return order;
}

Distinctness judgeDistinctness(const JudgedPose& winner, const std::vector<JudgedPose>& others,
                               const RankingOptions& options) {
  Distinctness d;
  for (const JudgedPose& p : others) {
    const double angle = angleDeg(p.R_camera_lidar, winner.R_camera_lidar);
    if (angle <= options.distinct_deg) continue;
    if (p.edge_score > d.runner_up_edge_score) {
      d.runner_up_edge_score = p.edge_score;
      d.runner_up_angle_deg = angle;
    }
    d.runner_up_information = std::max(d.runner_up_information, p.information);
  }
  const bool by_edges =
      d.runner_up_edge_score <= 0 || winner.edge_score >= options.min_edge_margin * d.runner_up_edge_score;
  const bool by_information =
      options.informed && winner.information >= options.min_information_margin * d.runner_up_information;
  d.distinct = by_edges || by_information;
  d.contradicted = d.runner_up_edge_score > options.min_edge_margin * std::max(winner.edge_score, 0.0);
  return d;
}

std::vector<std::size_t> edgeRivals(const JudgedPose& winner, const std::vector<JudgedPose>& others,
                                    const RankingOptions& options) {
  std::vector<std::size_t> blocking;
  for (std::size_t i = 0; i < others.size(); ++i)
    if (angleDeg(others[i].R_camera_lidar, winner.R_camera_lidar) > options.distinct_deg &&
        options.min_edge_margin * others[i].edge_score > winner.edge_score)
      blocking.push_back(i);
  std::stable_sort(blocking.begin(), blocking.end(),
                   [&](std::size_t a, std::size_t b) { return others[a].edge_score > others[b].edge_score; });
  std::vector<std::size_t> rivals;
  for (const std::size_t i : blocking) {
    const bool basin_taken = std::any_of(rivals.begin(), rivals.end(), [&](std::size_t r) {
      return angleDeg(others[i].R_camera_lidar, others[r].R_camera_lidar) <= options.distinct_deg;
    });
    if (!basin_taken) rivals.push_back(i);
  }
  return rivals;
}

}  // namespace raves
