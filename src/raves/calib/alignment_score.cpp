#include "raves/calib/alignment_score.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"
#include "raves/core/transform.hpp"
#include "raves/features/image_edges.hpp"

namespace raves {

namespace {

// Blurs a mask of edge hits into a proximity map peaking near 1 on an edge line, then subtracts the local mean
// over a window several blur widths wide (the chance level of that neighbourhood).
ImageF proximityMap(ImageF hits, double sigma) {
  cv::Mat m = asMat(hits);
  cv::GaussianBlur(m, m, cv::Size(), sigma);
  m *= std::sqrt(2 * std::numbers::pi) * sigma;  // a unit line blurred by sigma peaks at 1 / (sqrt(2 pi) sigma)
  cv::min(m, 1.0, m);
  cv::Mat local;
  const int window = 2 * int(std::ceil(4 * sigma)) + 1;
  cv::blur(m, local, cv::Size(window, window));
  m -= local;
  return hits;
}

// Orientation bin of a line direction angle in [0, pi), with the fractional position for soft assignment.
double binPosition(double angle, int bins) {
  double a = std::fmod(angle, std::numbers::pi);
  if (a < 0) a += std::numbers::pi;
  return a / std::numbers::pi * bins;
}

// The cosine of the widest angle off the optical axis at which a point images, from the bearings of the image
// border, a degree wider for safety; -1 (everything) when some border pixel has no bearing.
float minCosInView(const CameraModel& camera) {
  const double w = camera.width(), h = camera.height();
  double widest = 0.0;
  constexpr int kSteps = 64;
  for (int k = 0; k <= kSteps; ++k) {
    const double fx = k * w / kSteps - 0.5, fy = k * h / kSteps - 0.5;
    for (const Eigen::Vector2d& px : {Eigen::Vector2d(fx, -0.5), Eigen::Vector2d(fx, h - 0.5),
                                      Eigen::Vector2d(-0.5, fy), Eigen::Vector2d(w - 0.5, fy)}) {
      const auto bearing = camera.unproject(px);
      if (!bearing) return -1.0f;
      widest = std::max(widest, std::acos(std::clamp(bearing->normalized().z(), -1.0, 1.0)));
    }
  }
  return widest + kDegToRad >= std::numbers::pi ? -1.0f : float(std::cos(widest + kDegToRad));
}

}  // namespace

EdgeCloud subsampled(const EdgeCloud& edges, std::size_t max_points) {
  if (edges.size() <= max_points) return edges;
  EdgeCloud out;
  const double stride = double(edges.size()) / max_points;
  for (std::size_t k = 0; k < max_points; ++k) {
    const std::size_t i = std::size_t(k * stride);
    out.points.push_back(edges.points[i]);
    out.directions.push_back(edges.directions[i]);
  }
  return out;
}

AlignmentScorer::AlignmentScorer(const ImageEdges& edges, const CameraModel& camera, double scale, double sigma_px)
    : camera_(camera.scaled(scale)), min_cos_in_view_(minCosInView(*camera_)) {
  for (int k = 1; k < kBins; ++k)
    bin_boundaries_[k - 1] = {std::cos(k * std::numbers::pi / kBins), std::sin(k * std::numbers::pi / kBins)};
  const double widest = std::acos(double(min_cos_in_view_));
  if (min_cos_in_view_ > -1.0f && widest + kDegToRad < std::numbers::pi)
    min_cos_may_image_ = float(std::cos(widest + kDegToRad));
  const int w = camera_->width(), h = camera_->height();
  std::vector<ImageF> hits(kBins, ImageF(w, h, 1, 0.f));
  ImageF all(w, h, 1, 0.f);
  const double sx = double(w) / edges.width, sy = double(h) / edges.height;
  for (const auto& e : edges.pixels) {
    const int x = int(std::lround((e.position.x() + 0.5) * sx - 0.5));
    const int y = int(std::lround((e.position.y() + 0.5) * sy - 0.5));
    if (!all.contains(x, y)) continue;
    // Scaling merges several edge pixels into one map pixel: count each map pixel once per bin.
    all.at(x, y) = 1.f;
    const double pos = binPosition(std::atan2(e.normal.x(), -e.normal.y()), kBins) - 0.5;
    const int lo = int(std::floor(pos));
    const float frac = float(pos - lo);
    auto& a = hits[(lo + kBins) % kBins].at(x, y);
    auto& b = hits[(lo + 1) % kBins].at(x, y);
    a = std::max(a, 1.f - frac);
    b = std::max(b, frac);
  }
  for (auto& m : hits) oriented_.push_back(proximityMap(std::move(m), sigma_px));
  any_ = proximityMap(std::move(all), sigma_px);
}

double AlignmentScorer::score(const EdgeCloud& edges, const Eigen::Isometry3d& T) const {
  return score(edges, T, edges.size());
}

inline int AlignmentScorer::directionBin(Eigen::Vector2d dir) const {
  if (dir.y() < 0 || (dir.y() == 0 && dir.x() < 0)) dir = -dir;  // into [0, pi)
  int bin = 0;
  while (bin + 1 < kBins && bin_boundaries_[bin].x() * dir.y() - bin_boundaries_[bin].y() * dir.x() >= 0) ++bin;
  return bin;
}

EdgeCloud AlignmentScorer::mayImage(const EdgeCloud& edges, const Eigen::Vector3d& axis,
                                    const Eigen::Vector3d& centre) const {
  if (min_cos_may_image_ <= -1.0f) return edges;
  const Eigen::Vector3f a = axis.cast<float>(), c = centre.cast<float>();
  EdgeCloud out;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Eigen::Vector3f ray = edges.points[i] - c;
    if (a.dot(ray) < min_cos_may_image_ * ray.norm()) continue;
    out.points.push_back(edges.points[i]);
    out.directions.push_back(edges.directions[i]);
  }
  return out;
}

double AlignmentScorer::score(const EdgeCloud& edges, const Eigen::Isometry3d& T, std::size_t point_count) const {
  if (point_count == 0) return 0.0;
  // Through a known model its projection is inlined: the search and the verification score millions of points.
  double sum;
  if (const auto* pinhole = dynamic_cast<const PinholeCamera*>(camera_.get()))
    sum = scoreSum(*pinhole, edges, T);
  else if (const auto* fisheye = dynamic_cast<const FisheyeCamera*>(camera_.get()))
    sum = scoreSum(*fisheye, edges, T);
  else
    sum = scoreSum(*camera_, edges, T);
  return sum / double(point_count);
}

template <class StepPixel>
double AlignmentScorer::pointSum(const std::optional<Eigen::Vector2d>& px, bool directed, StepPixel step_pixel) const {
  if (!px || !camera_->inImage(*px)) return 0.0;
  const int x = int(px->x() + 0.5), y = int(px->y() + 0.5);
  if (!any_.contains(x, y)) return 0.0;
  if (!directed) return any_.at(x, y);
  const std::optional<Eigen::Vector2d> px2 = step_pixel();
  if (!px2) return 0.0;
  const Eigen::Vector2d dir = *px2 - *px;
  if (dir.squaredNorm() < 1e-6) return any_.at(x, y);  // the edge points at the camera: its image has no orientation
  return oriented_[directionBin(dir)].at(x, y);
}

template <class Camera>
double AlignmentScorer::scoreSum(const Camera& camera, const EdgeCloud& edges, const Eigen::Isometry3d& T) const {
  const Eigen::Matrix3f R = T.rotation().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  double sum = 0.0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Eigen::Vector3f pc = R * edges.points[i] + t;
    if (outsideView(pc)) continue;
    const Eigen::Vector3f& d = edges.directions[i];
    // The direction's image: project a second point a small step along the edge.
    sum += pointSum(camera.project(pc.cast<double>()), d.squaredNorm() >= 0.25f,
                    [&] { return camera.project((pc + (0.02f * pc.norm()) * (R * d)).cast<double>()); });
  }
  return sum;
}

std::vector<double> AlignmentScorer::scoreRolls(const EdgeCloud& in_view, std::span<const Eigen::Matrix3d> rotations,
                                                const Eigen::Vector3d& centre, std::size_t point_count) const {
  if (const auto* fisheye = dynamic_cast<const FisheyeCamera*>(camera_.get()); fisheye && point_count > 0)
    return fisheyeRolls(*fisheye, in_view, rotations, centre, point_count);
  std::vector<double> scores;
  for (const Eigen::Matrix3d& R : rotations) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = -(R * centre);
    scores.push_back(score(in_view, T, point_count));
  }
  return scores;
}

std::vector<double> AlignmentScorer::fisheyeRolls(const FisheyeCamera& camera, const EdgeCloud& in_view,
                                                  std::span<const Eigen::Matrix3d> rotations,
                                                  const Eigen::Vector3d& centre, std::size_t point_count) const {
  // Each point's (and its step's) off-axis scale, from the first rotation: the rolls share the axis.
  struct OffAxis {
    std::optional<double> point, step;
  };
  std::vector<OffAxis> off_axis(in_view.size());
  const Eigen::Vector3f c = centre.cast<float>();
  {
    const Eigen::Matrix3f R = rotations.front().cast<float>();
    for (std::size_t i = 0; i < in_view.size(); ++i) {
      const Eigen::Vector3f pc = R * (in_view.points[i] - c);
      if (outsideView(pc)) continue;
      off_axis[i].point = camera.offAxisScale(pc.head<2>().norm(), pc.z());
      const Eigen::Vector3f q = pc + (0.02f * pc.norm()) * (R * in_view.directions[i]);
      off_axis[i].step = camera.offAxisScale(q.head<2>().norm(), q.z());
    }
  }
  std::vector<double> scores;
  for (const Eigen::Matrix3d& rotation : rotations) {
    const Eigen::Matrix3f R = rotation.cast<float>();
    double sum = 0.0;
    for (std::size_t i = 0; i < in_view.size(); ++i) {
      if (!off_axis[i].point) continue;
      const Eigen::Vector3f pc = R * (in_view.points[i] - c);
      const Eigen::Vector3f& d = in_view.directions[i];
      sum += pointSum(camera.pixel(*off_axis[i].point, pc.x(), pc.y()), d.squaredNorm() >= 0.25f,
                      [&]() -> std::optional<Eigen::Vector2d> {
                        if (!off_axis[i].step) return std::nullopt;
                        const Eigen::Vector3f q = pc + (0.02f * pc.norm()) * (R * d);
                        return camera.pixel(*off_axis[i].step, q.x(), q.y());
                      });
    }
    scores.push_back(sum / double(point_count));
  }
  return scores;
}

double AlignmentScorer::peakContrast(const EdgeCloud& edges, const Eigen::Isometry3d& T, double offset_deg) const {
  const double at = score(edges, T);
  if (!(at > 0)) return 0.0;
  double around = 0.0;
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector3d axis = (k % 2 ? -1.0 : 1.0) * Eigen::Vector3d::Unit(k / 2);
    // Rotated about the camera centre, as a rotation error would be.
    const Eigen::Matrix3d dR = expSO3(axis * offset_deg * kDegToRad);
    Eigen::Isometry3d moved = T;
    moved.linear() = dR * T.linear();
    moved.translation() = dR * T.translation();
    around += score(edges, moved) / 6.0;
  }
  return (at - around) / at;
}

double AlignmentScorer::visibleFraction(const EdgeCloud& edges, const Eigen::Isometry3d& T) const {
  if (edges.size() == 0) return 0.0;
  std::size_t visible = 0;
  for (const auto& p : edges.points) {
    const Eigen::Vector3d pc = T * p.cast<double>();
    if (outsideView(pc.cast<float>())) continue;
    const auto px = camera_->project(pc);
    if (px && camera_->inImage(*px)) ++visible;
  }
  return double(visible) / double(edges.size());
}

namespace {

template <class Measure>
double pointWeighted(const std::vector<ScoredEdges>& pairs, Measure measure) {
  std::size_t total = 0;
  for (const auto& p : pairs) total += p.edges->size();
  double sum = 0.0;
  if (total == 0) return sum;
  for (const auto& p : pairs) sum += double(p.edges->size()) / double(total) * measure(p);
  return sum;
}

}  // namespace

double combinedScore(const std::vector<ScoredEdges>& pairs, const Eigen::Isometry3d& T) {
  return pointWeighted(pairs, [&](const ScoredEdges& p) { return p.scorer->score(*p.edges, T); });
}

double combinedVisibleFraction(const std::vector<ScoredEdges>& pairs, const Eigen::Isometry3d& T) {
  return pointWeighted(pairs, [&](const ScoredEdges& p) { return p.scorer->visibleFraction(*p.edges, T); });
}

double combinedPeakContrast(const std::vector<ScoredEdges>& pairs, const Eigen::Isometry3d& T) {
  return pointWeighted(pairs, [&](const ScoredEdges& p) { return p.scorer->peakContrast(*p.edges, T); });
}

}  // namespace raves
