#include "raves/matching/pose_ransac.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <random>

#include "raves/core/transform.hpp"

namespace raves {
namespace {

Eigen::Vector3d lidarDirection(const BearingCorrespondence& c) { return c.p_lidar.normalized(); }

std::vector<Eigen::Vector3d> directionsOf(const std::vector<BearingCorrespondence>& cs, const std::vector<int>& idx) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(idx.size());
  for (int i : idx) out.push_back(lidarDirection(cs[i]));
  return out;
}

std::vector<Eigen::Vector3d> bearingsOf(const std::vector<BearingCorrespondence>& cs, const std::vector<int>& idx) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(idx.size());
  for (int i : idx) out.push_back(cs[i].bearing_camera);
  return out;
}

Eigen::Isometry3d rotationOnly(const Eigen::Matrix3d& R) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  return T;
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// Matches usable by PnP: bearings in front of the camera, as normalised image coordinates.
struct PnPInput {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  std::vector<int> index;  ///< into the correspondences
};

PnPInput pnpInput(const std::vector<BearingCorrespondence>& cs, const std::vector<int>& subset, double max_off_axis_rad) {
  PnPInput in;
  const double min_z = std::cos(max_off_axis_rad);
  for (int i : subset) {
    const Eigen::Vector3d& b = cs[i].bearing_camera;
    if (b.z() < min_z) continue;
    in.object.emplace_back(cs[i].p_lidar.x(), cs[i].p_lidar.y(), cs[i].p_lidar.z());
    in.image.emplace_back(b.x() / b.z(), b.y() / b.z());
    in.index.push_back(i);
  }
  return in;
}

Eigen::Isometry3d fromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  Eigen::Vector3d omega, t;
  cv::cv2eigen(rvec, omega);
  cv::cv2eigen(tvec, t);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = expSO3(omega);
  T.translation() = t;
  return T;
}

void toRvecTvec(const Eigen::Isometry3d& T, cv::Mat& rvec, cv::Mat& tvec) {
  const Eigen::Vector3d omega = logSO3(T.linear());
  const Eigen::Vector3d t = T.translation();
  cv::eigen2cv(omega, rvec);
  cv::eigen2cv(t, tvec);
}

std::vector<int> allIndices(std::size_t n) {
  std::vector<int> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = int(i);
  return idx;
}

}  // namespace

double bearingError(const BearingCorrespondence& c, const Eigen::Isometry3d& T_camera_lidar) {
  const Eigen::Vector3d p = T_camera_lidar * c.p_lidar;
  if (p.norm() <= 0.0) return M_PI;
  return angleBetween(p, c.bearing_camera);
}

std::vector<int> bearingInliers(const std::vector<BearingCorrespondence>& correspondences,
                                const Eigen::Isometry3d& T_camera_lidar, double max_angle_rad) {
  std::vector<int> inliers;
  for (std::size_t i = 0; i < correspondences.size(); ++i)
    if (bearingError(correspondences[i], T_camera_lidar) < max_angle_rad) inliers.push_back(int(i));
  return inliers;
}

Eigen::Matrix3d alignDirections(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) H += from[i] * to[i].transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixV() * D * svd.matrixU().transpose();
}

std::optional<PoseHypothesis> ransacRotation(const std::vector<BearingCorrespondence>& correspondences,
                                             const PoseRansacOptions& options) {
  const int n = int(correspondences.size());
  if (n < std::max(2, options.min_inliers)) return std::nullopt;
  const double threshold = options.inlier_angle_deg * kDegToRad;
  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<int> best;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    const int i = pick(rng), j = pick(rng);
    const Eigen::Vector3d u1 = lidarDirection(correspondences[i]), u2 = lidarDirection(correspondences[j]);
    const Eigen::Vector3d& v1 = correspondences[i].bearing_camera;
    const Eigen::Vector3d& v2 = correspondences[j].bearing_camera;
    // A rotation keeps angles: pairs whose angular separations disagree cannot both be inliers.
    const double separation = angleBetween(u1, u2);
    if (i == j || separation < 2.0 * threshold || std::abs(separation - angleBetween(v1, v2)) > 2.0 * threshold)
      continue;
    const Eigen::Isometry3d T = rotationOnly(alignDirections({u1, u2}, {v1, v2}));
    auto inliers = bearingInliers(correspondences, T, threshold);
    if (inliers.size() > best.size()) best = std::move(inliers);
  }
  if (int(best.size()) < options.min_inliers) return std::nullopt;
  // Re-fit on the consensus until it stops changing (a few rounds at most).
  PoseHypothesis h{rotationOnly(alignDirections(directionsOf(correspondences, best), bearingsOf(correspondences, best))),
                   best, false};
  for (int round = 0; round < 5; ++round) {
    auto inliers = bearingInliers(correspondences, h.T_camera_lidar, threshold);
    if (inliers == h.inliers || int(inliers.size()) < options.min_inliers) break;
    h.inliers = std::move(inliers);
    h.T_camera_lidar =
        rotationOnly(alignDirections(directionsOf(correspondences, h.inliers), bearingsOf(correspondences, h.inliers)));
  }
  h.inliers = bearingInliers(correspondences, h.T_camera_lidar, threshold);
  if (int(h.inliers.size()) < options.min_inliers) return std::nullopt;
  return h;
}

std::optional<PoseHypothesis> ransacPnP(const std::vector<BearingCorrespondence>& correspondences,
                                        const PoseRansacOptions& options) {
  const PnPInput in = pnpInput(correspondences, allIndices(correspondences.size()),
                               options.pnp_max_off_axis_deg * kDegToRad);
  if (int(in.object.size()) < std::max(4, options.min_inliers)) return std::nullopt;
  cv::Mat rvec, tvec;
  std::vector<int> pnp_inliers;
  const bool found = cv::solvePnPRansac(in.object, in.image, cv::Mat::eye(3, 3, CV_64F), cv::noArray(), rvec, tvec,
                                        false, options.iterations, std::tan(options.inlier_angle_deg * kDegToRad),
                                        0.999, pnp_inliers, cv::SOLVEPNP_AP3P);
  if (!found || int(pnp_inliers.size()) < options.min_inliers) return std::nullopt;
  auto refined = refinePose(correspondences, fromRvecTvec(rvec, tvec), options);
  if (refined) refined->translation_estimated = true;
  return refined;
}

std::optional<PoseHypothesis> refinePose(const std::vector<BearingCorrespondence>& correspondences,
                                         const Eigen::Isometry3d& initial, const PoseRansacOptions& options) {
  const double threshold = options.inlier_angle_deg * kDegToRad;
  PoseHypothesis h{initial, bearingInliers(correspondences, initial, threshold), false};
  for (int round = 0; round < 5; ++round) {
    const PnPInput in = pnpInput(correspondences, h.inliers, options.pnp_max_off_axis_deg * kDegToRad);
    if (int(in.object.size()) < std::max(4, options.min_inliers)) break;
    cv::Mat rvec, tvec;
    toRvecTvec(h.T_camera_lidar, rvec, tvec);
    cv::solvePnPRefineLM(in.object, in.image, cv::Mat::eye(3, 3, CV_64F), cv::noArray(), rvec, tvec);
    const Eigen::Isometry3d T = fromRvecTvec(rvec, tvec);
    auto inliers = bearingInliers(correspondences, T, threshold);
    if (inliers.size() < h.inliers.size()) break;  // the refinement drifted away from its consensus
    const bool settled = inliers == h.inliers;
    h.T_camera_lidar = T;
    h.inliers = std::move(inliers);
    h.translation_estimated = true;
    if (settled) break;
  }
  if (int(h.inliers.size()) < options.min_inliers) return std::nullopt;
  return h;
}

}  // namespace raves
