#include "raves/matching/guided_matching.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"
#include "raves/core/transform.hpp"
#include "raves/matching/matching_views.hpp"
#include "raves/render/lidar_image.hpp"

namespace raves {
namespace {

// Gradient magnitude after a light blur: LiDAR reflectivity and visible albedo differ in level and even in sign,
// their edges less so.
cv::Mat gradientMagnitude(const cv::Mat& image, double to_unit) {
  cv::Mat blurred, gx, gy, magnitude;
  image.convertTo(blurred, CV_32F, to_unit);
  cv::GaussianBlur(blurred, blurred, cv::Size(), 1.5);
  cv::Sobel(blurred, gx, CV_32F, 1, 0);
  cv::Sobel(blurred, gy, CV_32F, 0, 1);
  cv::magnitude(gx, gy, magnitude);
  return magnitude;
}

// Where a correlation peak lies between pixels: a parabola through it and its neighbours, per axis.
Eigen::Vector2d subpixelOffset(const cv::Mat& correlation, const cv::Point& peak) {
  auto vertex = [](float before, float at, float after) {
    const float curvature = before - 2 * at + after;
    return curvature < 0 ? std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5) : 0.0;
  };
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  const float at = correlation.at<float>(peak);
  if (peak.x > 0 && peak.x + 1 < correlation.cols)
    offset.x() = vertex(correlation.at<float>(peak.y, peak.x - 1), at, correlation.at<float>(peak.y, peak.x + 1));
  if (peak.y > 0 && peak.y + 1 < correlation.rows)
    offset.y() = vertex(correlation.at<float>(peak.y - 1, peak.x), at, correlation.at<float>(peak.y + 1, peak.x));
  return offset;
}

struct PreparedPair {
  PointCloud rendered_points;            // the cloud, or its subsample
  std::vector<std::size_t> cloud_index;  // of each rendered point in the cloud
  cv::Mat camera_gradient;               // of the working-size grey image
};

PreparedPair prepare(const GuidedPair& pair, const CameraModel& working, std::size_t max_points) {
  PreparedPair prepared;
  const std::size_t n = pair.cloud->size(), kept = std::min(n, max_points);
  for (std::size_t k = 0; k < kept; ++k) prepared.cloud_index.push_back(k * n / kept);
  prepared.rendered_points = pair.cloud->select(prepared.cloud_index);
  prepared.camera_gradient = gradientMagnitude(asMat(workingGrey(*pair.image, working)), 1.0 / 255.0);
  return prepared;
}

// The patch of each cell with the most gradient energy, found again in the camera's gradient within `radius` of
// where the rendering puts it; only clear, unambiguous peaks are kept.
void matchPair(const PreparedPair& pair, int pair_index, const CameraModel& working, double to_full,
               const Eigen::Isometry3d& T, int radius, const GuidedMatchingOptions& options,
               std::vector<LiftedMatch>& out) {
  LidarImageOptions render;
  render.splat_radius = 2;
  render.fill_holes_radius = 3;
  const LidarImage rendered = renderLidarImage(pair.rendered_points, working, T, render);
  const cv::Mat lidar_gradient = gradientMagnitude(asMat(rendered.intensity), 1.0);
  const int r = options.patch_radius_px, size = 2 * r + 1;
  // Whole patches of returns only: the rendering's border is no texture.
  cv::Mat covered;
  cv::erode(asMat(rendered.depth) > 0, covered, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(size, size)));
  cv::Mat energy;
  cv::boxFilter(lidar_gradient, energy, -1, cv::Size(size, size));
  const int margin = r + radius, cell = radius <= options.narrow_round_px ? options.narrow_cell_px : 2 * r;
  const cv::Rect image_rect(0, 0, lidar_gradient.cols, lidar_gradient.rows);
  for (int top = margin - r; top + r + margin < lidar_gradient.rows; top += cell)
    for (int left = margin - r; left + r + margin < lidar_gradient.cols; left += cell) {
      const cv::Rect area = cv::Rect(left, top, cell, cell) & image_rect;
      const cv::Mat mask = covered(area);
      if (cv::countNonZero(mask) == 0) continue;
      cv::Point best_in_area;
      cv::minMaxLoc(energy(area), nullptr, nullptr, nullptr, &best_in_area, mask);
      const int px = area.x + best_in_area.x, py = area.y + best_in_area.y;
      if (px < margin || py < margin || px + margin >= lidar_gradient.cols || py + margin >= lidar_gradient.rows)
        continue;
      const cv::Mat patch = lidar_gradient(cv::Rect(px - r, py - r, size, size));
      cv::Scalar mean, deviation;
      cv::meanStdDev(patch, mean, deviation);
      if (deviation[0] < 1e-3) continue;
      const cv::Mat window = pair.camera_gradient(cv::Rect(px - margin, py - margin, 2 * margin + 1, 2 * margin + 1));
      cv::Mat correlation;
      cv::matchTemplate(window, patch, correlation, cv::TM_CCOEFF_NORMED);
      double best = 0.0, second = 0.0;
      cv::Point peak;
      cv::minMaxLoc(correlation, nullptr, &best, nullptr, &peak);
      if (best < options.min_correlation) continue;
      const Eigen::Vector2d shift = Eigen::Vector2d(peak.x - radius, peak.y - radius) + subpixelOffset(correlation, peak);
      cv::circle(correlation, peak, 6, cv::Scalar(-1.0), cv::FILLED);
      cv::minMaxLoc(correlation, nullptr, &second);
      if (second > options.max_second_peak * best) continue;
      const auto points = rendered.pointsAt(px, py);
      if (points.empty()) continue;
      // The patch moved by `shift`, and so did the point lifted from its centre pixel, which its splat may cover
      // from a pixel or two away.
      const Eigen::Vector3d p_lidar = pair.rendered_points.points[points.front()].cast<double>();
      const auto rendered_at = working.project(T * p_lidar);
      if (!rendered_at) continue;
      const Eigen::Vector2d q_working = *rendered_at + shift;
      const auto bearing = working.unproject(q_working);
      if (!bearing) continue;
      LiftedMatch m;
      m.p_lidar = p_lidar;
      m.q_image = (q_working.array() + 0.5) * to_full - 0.5;
      m.bearing_camera = bearing->normalized();
      m.point_index = std::uint32_t(pair.cloud_index[points.front()]);
      m.view = pair_index;
      m.score = float(best);
      out.push_back(m);
    }
}

// Whether a round's PnP pose is a step its matches can be trusted with.
bool withinStep(const Eigen::Isometry3d& next, const Eigen::Isometry3d& from, const GuidedMatchingOptions& options) {
  return rotationAngleDeg(next.rotation() * from.rotation().transpose()) <= options.max_rotation_step_deg &&
         (next.inverse().translation() - from.inverse().translation()).norm() <= options.max_centre_step_m;
}

}  // namespace

double guidedInlierPx(const CameraModel& camera, const GuidedMatchingOptions& options) {
  return options.inlier_px * std::max(1.0, camera.width() / double(options.max_image_width));
}

std::optional<GuidedPose> guidedPose(const std::vector<GuidedPair>& pairs, const CameraModel& camera,
                                     const Eigen::Isometry3d& start, const GuidedMatchingOptions& options) {
  const double scale = std::min(1.0, double(options.max_image_width) / camera.width());
  const auto working = camera.scaled(scale);
  std::vector<PreparedPair> prepared;
  for (const GuidedPair& p : pairs) prepared.push_back(prepare(p, *working, options.max_points));

  PoseRansacOptions pnp;
  pnp.inlier_angle_deg = options.inlier_px * pixelAngleRad(*working) * kRadToDeg;
  pnp.min_inliers = options.min_inliers;
  std::optional<GuidedPose> result;
  Eigen::Isometry3d T = start;
  for (const int radius : options.search_radii_px) {
    std::vector<LiftedMatch> matches;
    for (std::size_t i = 0; i < prepared.size(); ++i)
      matchPair(prepared[i], int(i), *working, 1.0 / scale, T, radius, options, matches);
    std::vector<BearingCorrespondence> correspondences;
    for (const LiftedMatch& m : matches) correspondences.push_back({m.p_lidar, m.bearing_camera});
    const auto solved = ransacPnP(correspondences, pnp);
    // A round whose matches went wrong (no PnP pose, or a step too long to trust) ends the rounds once the pose
    // has moved; before that, the next, narrower window tries from the same pose.
    if (!solved || !withinStep(solved->T_camera_lidar, T, options)) {
      if (result) break;
      continue;
    }
    T = solved->T_camera_lidar;
    if (!result) result.emplace();
    result->T_camera_lidar = T;
    result->inliers.clear();
    for (const int i : solved->inliers) result->inliers.push_back(matches[i]);
    ++result->rounds;
  }
  if (result && result->rounds < 2) return std::nullopt;
  return result;
}

}  // namespace raves
