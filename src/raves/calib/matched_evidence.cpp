#include "raves/calib/matched_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace raves {

double angularDensity(const PointCloud& cloud) {
  std::vector<std::uint32_t> cells(180 * 360, 0);  // 1 x 1 degree cells of elevation x azimuth
  std::size_t counted = 0, occupied = 0;
  for (const auto& p : cloud.points) {
    const double range = p.norm();
    if (!(range > 0)) continue;
    const int azimuth = int(std::floor(std::atan2(p.y(), p.x()) * 180.0 / std::numbers::pi)) + 180;
    const int elevation = int(std::floor(std::asin(p.z() / range) * 180.0 / std::numbers::pi)) + 90;
    occupied += cells[std::min(elevation, 179) * 360 + std::min(azimuth, 359)]++ == 0;
    ++counted;
  }
  return occupied ? double(counted) / double(occupied) : 0.0;
}

MatchedEvidence matchedEvidence(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                                const Matcher& matcher, double min_density) {
  MatchedEvidence evidence;
  const double density = angularDensity(cloud);
  if (density < min_density) {
    evidence.skipped_because = "the cloud is too sparse for a photo-like intensity image (" +
                               std::to_string(int(density)) + " points per square degree)";
    return evidence;
  }
  MatchRouteOptions options;
  MatchRouteResult route = runMatchRoute(cloud, image, camera, matcher, options);
  evidence.matches = std::move(route.matches);
  // A local map rendered at the photo-like width is still speckled where its points spread over surfaces seen
  // from many places; at half the width each pixel gathers four times as many. On a simulated HDL-64 street map
  // (7513) the full width found 2 right matches of 515 and no candidate, half of it 11 of 224 and two candidates
  // 1.1-1.3 deg from the truth. Only where the full width found nothing: on a dense scan (7211) with one candidate
  // at the full width, adding the narrower width's took the answer from 0.27 to 3.6 deg off.
  options.max_image_width /= 2;
  if (route.candidates.empty() && camera.width() > options.max_image_width) {
    route = runMatchRoute(cloud, image, camera, matcher, options);
    evidence.matches.insert(evidence.matches.end(), route.matches.begin(), route.matches.end());
  }
  for (const MatchedCandidate& c : route.candidates) evidence.candidates.push_back({c.T_camera_lidar, 0.0});
  return evidence;
}

GuidedMatchingOptions guidedMatchingFor(double density) {
  GuidedMatchingOptions options;
  if (density < kPhotoLikeDensity)
    options.max_image_width = int(std::lround(options.max_image_width * (density / kPhotoLikeDensity)));
  return options;
}

std::optional<GuidedEvidence> guidedEvidence(const std::vector<GuidedPair>& pairs, const CameraModel& camera,
                                             const Eigen::Isometry3d& T_camera_lidar) {
  double density = kPhotoLikeDensity;
  for (const GuidedPair& p : pairs) density = std::min(density, angularDensity(*p.cloud));
  if (density < kMinGuidedDensity) return std::nullopt;
  const GuidedMatchingOptions options = guidedMatchingFor(density);
  const auto guided = guidedPose(pairs, camera, T_camera_lidar, options);
  if (!guided) return std::nullopt;
  GuidedEvidence evidence{guided->T_camera_lidar, {}, guided->rounds, guidedInlierPx(camera, options),
                          density < kPhotoLikeDensity};
  for (const LiftedMatch& m : guided->inliers)
    evidence.points.points.push_back({m.p_lidar, m.q_image, FeatureKind::IntensityPoint, m.view});
  return evidence;
}

FactorSet agreeingPointFactors(const std::vector<LiftedMatch>& matches, const CameraModel& camera,
                               const Eigen::Isometry3d& T_camera_lidar, double max_px, int pair) {
  FactorSet factors;
  for (const LiftedMatch& m : matches) {
    const auto pixel = camera.project(T_camera_lidar * m.p_lidar);
    if (pixel && (*pixel - m.q_image).norm() <= max_px)
      factors.points.push_back({m.p_lidar, m.q_image, FeatureKind::IntensityPoint, pair});
  }
  return factors;
}

}  // namespace raves
