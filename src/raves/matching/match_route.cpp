#include "raves/matching/match_route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <tbb/parallel_for.h>

#include "raves/core/opencv_bridge.hpp"
#include "raves/core/transform.hpp"
#include "raves/matching/matching_views.hpp"
#include "raves/render/lidar_image.hpp"

namespace raves {
namespace {

/// The intensity rendering as the matcher sees it: 0 where there is no return, 1..255 elsewhere.
ImageU8 lidarGrey(const LidarImage& rendered) {
  ImageU8 grey(rendered.intensity.width, rendered.intensity.height);
  for (std::size_t i = 0; i < grey.data.size(); ++i)
    if (rendered.depth.data[i] > 0)
      grey.data[i] = std::uint8_t(std::clamp(std::lround(rendered.intensity.data[i] * 255.0f), 1L, 255L));
  return grey;
}

/// The nearest point listed at a pixel within `radius` of `pixel` (filled pixels list none).
std::optional<std::uint32_t> pointNear(const LidarImage& rendered, const Eigen::Vector2f& pixel, int radius) {
  const int cx = int(std::lround(pixel.x())), cy = int(std::lround(pixel.y()));
  float best = std::numeric_limits<float>::infinity();
  std::optional<std::uint32_t> found;
  for (int y = cy - radius; y <= cy + radius; ++y)
    for (int x = cx - radius; x <= cx + radius; ++x) {
      if (!rendered.intensity.contains(x, y)) continue;
      const auto points = rendered.pointsAt(x, y);
      const float d = (Eigen::Vector2f(float(x), float(y)) - pixel).squaredNorm();
      if (!points.empty() && d < best) best = d, found = points.front();
    }
  return found;
}

/// One view's matches: how many the matcher found, and those lifted to a LiDAR point and a camera bearing.
struct ViewMatches {
  int found = 0;
  std::vector<LiftedMatch> lifted;
};

ViewMatches liftedMatches(const PointCloud& cloud, const VirtualCamera& view, int index, const PreparedCamera& prepared,
                          const CameraModel& working, const CameraModel& camera, const LidarImageOptions& render) {
  const LidarImage rendered = renderLidarImage(cloud, *view.camera, view.T_camera_lidar, render);
  const auto matches = prepared.match(lidarGrey(rendered));
  ViewMatches out;
  out.found = int(matches.size());
  for (const ImageMatch& m : matches) {
    const auto point = pointNear(rendered, m.lidar_pixel, render.fill_holes_radius + 1);
    const auto bearing = working.unproject(m.camera_pixel.cast<double>());
    if (!point || !bearing) continue;
    const auto q = camera.project(*bearing);
    if (!q) continue;
    out.lifted.push_back({cloud.points[*point].cast<double>(), *q, *bearing, *point, index, m.score});
  }
  return out;
}

std::vector<BearingCorrespondence> bearingsOf(const std::vector<LiftedMatch>& matches, const std::vector<int>& subset) {
  std::vector<BearingCorrespondence> out;
  out.reserve(subset.size());
  for (int i : subset) out.push_back({matches[i].p_lidar, matches[i].bearing_camera});
  return out;
}

/// Candidates from one group of matches (one view, or all pooled).
void solveGroup(const std::vector<LiftedMatch>& matches, const std::vector<int>& group, int view,
                const MatchRouteOptions& options, double pnp_inlier_deg, std::vector<MatchedCandidate>& out) {
  const auto correspondences = bearingsOf(matches, group);
  PoseRansacOptions rotation_options;
  rotation_options.iterations = options.ransac_iterations;
  rotation_options.inlier_angle_deg = options.rotation_inlier_deg;
  rotation_options.min_inliers = options.min_inliers;
  rotation_options.seed = options.seed;
  PoseRansacOptions pose_options = rotation_options;
  pose_options.inlier_angle_deg = pnp_inlier_deg;

  std::vector<std::pair<PoseHypothesis, std::string>> hypotheses;
  if (auto rotation = ransacRotation(correspondences, rotation_options)) {
    // The translation is kept only when it explains at least as many matches as the rotation alone.
    auto refined = refinePose(correspondences, rotation->T_camera_lidar, pose_options);
    const double ranking = options.rotation_inlier_deg * kDegToRad;
    if (refined && bearingInliers(correspondences, refined->T_camera_lidar, ranking).size() >= rotation->inliers.size())
      hypotheses.emplace_back(std::move(*refined), "rotation+pnp");
    else
      hypotheses.emplace_back(std::move(*rotation), "rotation");
  }
  if (auto pnp = ransacPnP(correspondences, pose_options)) hypotheses.emplace_back(std::move(*pnp), "pnp");

  for (auto& [hypothesis, solver] : hypotheses) {
    MatchedCandidate candidate;
    candidate.T_camera_lidar = hypothesis.T_camera_lidar;
    candidate.solver = solver;
    candidate.view = view;
    candidate.translation_estimated = hypothesis.translation_estimated;
    for (int i : bearingInliers(correspondences, hypothesis.T_camera_lidar, options.rotation_inlier_deg * kDegToRad))
      candidate.inliers.push_back(matches[group[i]]);
    if (int(candidate.inliers.size()) >= options.min_inliers) out.push_back(std::move(candidate));
  }
}

std::vector<MatchedCandidate> bestDistinct(std::vector<MatchedCandidate> candidates, double duplicate_deg) {
  std::stable_sort(candidates.begin(), candidates.end(), [](const MatchedCandidate& a, const MatchedCandidate& b) {
    if (a.inliers.size() != b.inliers.size()) return a.inliers.size() > b.inliers.size();
    return a.translation_estimated && !b.translation_estimated;
  });
  std::vector<MatchedCandidate> kept;
  for (auto& c : candidates) {
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const MatchedCandidate& k) {
      return rotationAngleDeg(k.T_camera_lidar.linear().transpose() * c.T_camera_lidar.linear()) < duplicate_deg;
    });
    if (!duplicate) kept.push_back(std::move(c));
  }
  return kept;
}

}  // namespace

MatchRouteResult runMatchRoute(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                               const Matcher& matcher, const MatchRouteOptions& options) {
  if (!image.empty() && (image.width != camera.width() || image.height != camera.height()))
    throw std::invalid_argument("runMatchRoute: the image size differs from the camera's");
  MatchRouteResult result;
  if (cloud.empty() || image.empty()) return result;

  const double scale = std::min(1.0, double(options.max_image_width) / camera.width());
  const auto working = camera.scaled(scale);
  const ImageU8 grey = workingGrey(image, *working);
  const MatchingViewOptions view_options{options.panorama_above_deg, options.panorama_views,
                                         options.panorama_view_fov_deg, options.max_view_size};
  const auto views = matchingViews(cloud, *working, view_options);
  LidarImageOptions render;
  render.splat_radius = options.splat_radius;
  render.fill_holes_radius = options.fill_holes_radius;
  render.min_depth = options.min_range_m;

  const auto prepared = matcher.prepare(grey);
  std::vector<ViewMatches> per_view(views.size());
  const auto matchView = [&](std::size_t v) {
    per_view[v] = liftedMatches(cloud, views[v], int(v), *prepared, *working, camera, render);
  };
  if (matcher.concurrent())
    tbb::parallel_for(std::size_t(0), views.size(), matchView);
  else
    for (std::size_t v = 0; v < views.size(); ++v) matchView(v);

  std::vector<std::vector<int>> groups(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    result.matches_per_view.push_back(per_view[v].found);
    for (LiftedMatch& m : per_view[v].lifted) {
      groups[v].push_back(int(result.matches.size()));
      result.matches.push_back(std::move(m));
    }
  }

  const double pnp_inlier_deg = options.pnp_inlier_px * pixelAngleRad(camera) * kRadToDeg;
  std::vector<MatchedCandidate> candidates;
  for (std::size_t v = 0; v < groups.size(); ++v)
    solveGroup(result.matches, groups[v], int(v), options, pnp_inlier_deg, candidates);
  if (groups.size() > 1) {
    std::vector<int> all(result.matches.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
    solveGroup(result.matches, all, -1, options, pnp_inlier_deg, candidates);
  }
  result.candidates = bestDistinct(std::move(candidates), options.duplicate_deg);
  return result;
}

ImageU8 workingGrey(const ImageU8& image, const CameraModel& working) {
  cv::Mat grey = greyMat(image);
  if (grey.cols != working.width() || grey.rows != working.height())
    cv::resize(grey, grey, cv::Size(working.width(), working.height()), 0, 0, cv::INTER_AREA);
  return fromMat<std::uint8_t>(grey);
}

std::vector<MatchedCandidate> matchCandidates(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                                              const Matcher& matcher, const MatchRouteOptions& options) {
  return runMatchRoute(cloud, image, camera, matcher, options).candidates;
}

}  // namespace raves
