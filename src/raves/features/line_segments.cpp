#include "raves/features/line_segments.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "raves/core/opencv_bridge.hpp"

namespace raves {

Eigen::Vector2f LineSegment2D::direction() const {
  const Eigen::Vector2f d = b - a;
  const float n = d.norm();
  return n > 0.0f ? Eigen::Vector2f(d / n) : Eigen::Vector2f(1.0f, 0.0f);
}

Eigen::Vector2f LineSegment2D::normal() const {
  const Eigen::Vector2f d = direction();
  return Eigen::Vector2f(-d.y(), d.x());
}

float LineSegment2D::distanceToSegment(const Eigen::Vector2f& p) const {
  const Eigen::Vector2f d = b - a;
  const float l2 = d.squaredNorm();
  const float t = l2 > 0.0f ? std::clamp((p - a).dot(d) / l2, 0.0f, 1.0f) : 0.0f;
  return (p - (a + t * d)).norm();
}

std::vector<LineSegment2D> detectLineSegments(const ImageU8& image, const LineSegmentOptions& options) {
  if (image.empty()) throw std::invalid_argument("detectLineSegments: empty image");
  cv::Mat grey = greyMat(image);
  if (options.blur_sigma > 0.0) {
    cv::Mat blurred;
    cv::GaussianBlur(grey, blurred, cv::Size(0, 0), options.blur_sigma);
    grey = blurred;
  }
  cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
  std::vector<cv::Vec4f> lines;
  std::vector<double> widths;
  lsd->detect(grey, lines, widths);
  std::vector<LineSegment2D> out;
  out.reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    LineSegment2D s;
    s.a = Eigen::Vector2f(lines[i][0], lines[i][1]);
    s.b = Eigen::Vector2f(lines[i][2], lines[i][3]);
    s.width = i < widths.size() ? float(widths[i]) : 1.0f;
    out.push_back(s);
  }
  if (options.merge_collinear)
    out = mergeCollinearSegments(std::move(out), options.merge_max_angle_deg, options.merge_max_offset_px,
                                 options.merge_max_gap_px);
  std::erase_if(out, [&](const LineSegment2D& s) { return s.length() < options.min_length; });
  std::stable_sort(out.begin(), out.end(), [](const auto& l, const auto& r) { return l.length() > r.length(); });
  return out;
}

std::vector<LineSegment2D> mergeCollinearSegments(std::vector<LineSegment2D> segments, float max_angle_deg,
                                                  float max_offset_px, float max_gap_px) {
  const float cosMax = std::cos(max_angle_deg * float(M_PI) / 180.0f);
  bool merged = true;
  while (merged) {
    merged = false;
    std::stable_sort(segments.begin(), segments.end(),
                     [](const auto& l, const auto& r) { return l.length() > r.length(); });
    std::vector<bool> gone(segments.size(), false);
    for (std::size_t i = 0; i < segments.size(); ++i) {
      if (gone[i]) continue;
      for (std::size_t j = i + 1; j < segments.size(); ++j) {
        if (gone[j]) continue;
        LineSegment2D& s = segments[i];
        const LineSegment2D& t = segments[j];
        const Eigen::Vector2f d = s.direction();
        if (std::abs(d.dot(t.direction())) < cosMax) continue;
        if (std::abs(s.signedDistance(t.a)) > max_offset_px || std::abs(s.signedDistance(t.b)) > max_offset_px)
          continue;
        // Intervals along s's direction; the gap between them must be small.
        const float s0 = 0.0f, s1 = s.length();
        const float ta = d.dot(t.a - s.a), tb = d.dot(t.b - s.a);
        const float t0 = std::min(ta, tb), t1 = std::max(ta, tb);
        const float gap = std::max(t0 - s1, s0 - t1);
        if (gap > max_gap_px) continue;
        const float lo = std::min(s0, t0), hi = std::max(s1, t1);
        // Refit the line through the length-weighted endpoints, then span [lo, hi] along it.
        const Eigen::Vector2f origin = s.a;
        const float offset = (s.length() * 0.0f + t.length() * 0.5f * (s.signedDistance(t.a) + s.signedDistance(t.b))) /
                             (s.length() + t.length());
        const Eigen::Vector2f n = s.normal();
        LineSegment2D m;
        m.a = origin + lo * d + offset * n;
        m.b = origin + hi * d + offset * n;
        m.width = std::max(s.width, t.width);
        s = m;
        gone[j] = true;
        merged = true;
      }
    }
    std::vector<LineSegment2D> kept;
    for (std::size_t i = 0; i < segments.size(); ++i)
      if (!gone[i]) kept.push_back(segments[i]);
    segments.swap(kept);
  }
  return segments;
}

}  // namespace raves
