// Geometry agrees between the sensors under the ground truth: LiDAR depth discontinuities, projected with
// T_camera_lidar, fall on image edges in noise-free renders.
//
// What a discontinuity tells: a ring's consecutive firings straddle a silhouette, the nearer return on the
// object, the next firing past it. The silhouette is therefore somewhere on the segment between the two
// firing directions (at the object's depth), a LiDAR step long (1.8 px here), not at the nearer point. The
// image edge is located to a fraction of a pixel: gradient-magnitude maxima across the edge, refined by a
// parabola. A discontinuity agrees when such an edge point lies within 1 px of its segment.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"
#include "raves/core/transform.hpp"
#include "raves/sim/simulation.hpp"

namespace raves::sim {
namespace {

// Sub-pixel edge points with their normals, bucketed by the pixel they fall in.
class EdgeMap {
 public:
  EdgeMap(const ImageU8& image, float min_magnitude) : width_(image.width), height_(image.height), buckets_(std::size_t(width_) * height_) {
    cv::Mat grey, gx, gy;
    cv::cvtColor(asMat(image), grey, cv::COLOR_BGR2GRAY);
    grey.convertTo(grey, CV_32F);
    cv::Sobel(grey, gx, CV_32F, 1, 0, 3);
    cv::Sobel(grey, gy, CV_32F, 0, 1, 3);
    cv::Mat magnitude;
    cv::magnitude(gx, gy, magnitude);
    const auto sample = [&](double x, double y) {  // bilinear
      const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
      const double fx = x - x0, fy = y - y0;
      const auto m = [&](int u, int v) { return double(magnitude.at<float>(v, u)); };
      return (1 - fy) * ((1 - fx) * m(x0, y0) + fx * m(x0 + 1, y0)) + fy * ((1 - fx) * m(x0, y0 + 1) + fx * m(x0 + 1, y0 + 1));
    };
    for (int y = 2; y < height_ - 2; ++y)
      for (int x = 2; x < width_ - 2; ++x) {
        const double m = magnitude.at<float>(y, x);
        if (m < min_magnitude) continue;
        const Eigen::Vector2d n = Eigen::Vector2d(gx.at<float>(y, x), gy.at<float>(y, x)) / m;  // across the edge
        const double before = sample(x - n.x(), y - n.y()), after = sample(x + n.x(), y + n.y());
        if (m < before || m <= after) continue;  // not the maximum across the edge
        const double curvature = before - 2 * m + after;
        const double offset = curvature < 0 ? std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5) : 0.0;
        const Eigen::Vector2d p = Eigen::Vector2d(x, y) + offset * n;
        buckets_[std::size_t(std::lround(p.y())) * width_ + std::size_t(std::lround(p.x()))].push_back({p, n});
      }
  }

  /// Distance from the segment a-b to the nearest image edge that it crosses rather than runs along (edge
  /// normal within 60 degrees of the segment); large when none is within a few pixels. Edge points come one
  /// per pixel along an edge, so each stands for the edge's tangent line up to a pixel on either side.
  double distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    double best = 1e9;
    const int x0 = int(std::floor(std::min(a.x(), b.x()))) - 2, x1 = int(std::ceil(std::max(a.x(), b.x()))) + 2;
    const int y0 = int(std::floor(std::min(a.y(), b.y()))) - 2, y1 = int(std::ceil(std::max(a.y(), b.y()))) + 2;
    const Eigen::Vector2d ab = b - a;
    for (int y = std::max(0, y0); y <= std::min(height_ - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(width_ - 1, x1); ++x)
        for (const auto& [p, n] : buckets_[std::size_t(y) * width_ + x]) {
          if (std::abs(n.dot(ab.normalized())) < 0.5) continue;
          // Signed distances of the ends to the tangent line; the segment's nearest point to the line.
          const double da = (a - p).dot(n), db = (b - p).dot(n);
          const double t = da * db <= 0 ? da / (da - db) : std::abs(da) < std::abs(db) ? 0.0 : 1.0;
          const Eigen::Vector2d closest = a + t * ab;
          const Eigen::Vector2d along(-n.y(), n.x());
          if (std::abs((closest - p).dot(along)) > 1.0) continue;
          best = std::min(best, da * db <= 0 ? 0.0 : std::min(std::abs(da), std::abs(db)));
        }
    return best;
  }

 private:
  int width_, height_;
  struct EdgePoint {
    Eigen::Vector2d position, normal;
  };
  std::vector<std::vector<EdgePoint>> buckets_;
};

struct Agreement {
  int tested = 0, on_edge = 0;
  double fraction() const { return tested ? double(on_edge) / tested : 0.0; }
};

// A noise-free render has no noise to reject: a step of 5 grey levels (Sobel magnitude 20) is an edge.
constexpr float kEdgeMagnitude = 20.0f;

// A ring's step from one firing to the next that is a clean occlusion boundary: a range jump much larger than
// the steps just before and after it, so that both sides are locally smooth surfaces. This leaves out surfaces
// seen at grazing angles (range growing steadily from firing to firing, no boundary) and objects a single
// firing wide (both their sides in one firing step, narrower than the image can separate).
struct Discontinuity {
  std::size_t near, far;  ///< point indices
};

std::vector<Discontinuity> findDiscontinuities(const SimulatedCase& c) {
  const PointCloud& cloud = c.clouds[0];
  const double column_dt = 1.0 / (c.lidar.columns_per_revolution * c.lidar.rotation_hz);
  struct Return {
    std::int64_t column;
    float range;
    std::size_t index;
  };
  std::vector<std::vector<Return>> rings(c.lidar.beams);  // points are in firing order
  for (std::size_t i = 0; i < cloud.size(); ++i)
    rings[cloud.ring[i]].push_back({std::llround(cloud.time[i] / column_dt), cloud.points[i].norm(), i});
  std::vector<Discontinuity> out;
  for (const std::vector<Return>& ring : rings)
    for (std::size_t k = 2; k + 1 < ring.size(); ++k) {
      const Return &a = ring[k - 2], &b = ring[k - 1], &e = ring[k], &f = ring[k + 1];
      if (b.column - a.column != 1 || e.column - b.column != 1 || f.column - e.column != 1) continue;
      const float jump = std::abs(e.range - b.range);
      if (jump < 0.25f * std::min(b.range, e.range) + 0.3f) continue;
      if (std::abs(b.range - a.range) > jump / 4 || std::abs(f.range - e.range) > jump / 4) continue;
      out.push_back(b.range < e.range ? Discontinuity{b.index, e.index} : Discontinuity{e.index, b.index});
    }
  return out;
}

Agreement edgeAgreement(const SimulatedCase& c, const std::vector<Discontinuity>& discontinuities, const EdgeMap& edges,
                        const Eigen::Isometry3d& T_camera_lidar) {
  Agreement a;
  for (const Discontinuity& d : discontinuities) {
    const Eigen::Vector3f& near = c.clouds[0].points[d.near];
    const Eigen::Vector3f& far = c.clouds[0].points[d.far];
    const Eigen::Vector3d p = T_camera_lidar * near.cast<double>();
    const Eigen::Vector3d q = T_camera_lidar * (far.normalized() * near.norm()).cast<double>();
    if (p.z() < 1.0) continue;
    const auto pp = c.camera->project(p), pq = c.camera->project(q);
    if (!pp || !pq || !c.camera->inImage(*pp, 6)) continue;
    ++a.tested;
    a.on_edge += edges.distanceToSegment(*pp, *pq) <= 1.0;
  }
  return a;
}

SimulatedCase noiseFreeCase(SceneKind scene, std::uint64_t seed) {
  SimulationOptions o;
  o.scene = scene;
  o.lidar = LidarKind::Vlp16;
  o.camera = CameraKind::Pinhole;
  o.image_width = 640;  // 0.11 deg per pixel: a VLP-16 azimuth step (0.2 deg) is 1.8 px
  o.seed = seed;
  o.noiseFree();
  return simulate(o);
}

Eigen::Isometry3d yawed(const Eigen::Isometry3d& T_camera_lidar, double degrees) {
  return Eigen::AngleAxisd(degrees * kDegToRad, Eigen::Vector3d::UnitY()) * T_camera_lidar;
}

TEST(DepthEdges, ProjectedDiscontinuitiesLieOnImageEdges) {
  Agreement truth, half_degree, one_degree;  // over all cases
  for (auto [scene, seed] : {std::pair{SceneKind::Outdoor, 1}, {SceneKind::Outdoor, 2}, {SceneKind::Indoor, 2}, {SceneKind::Indoor, 3},
                             {SceneKind::SemiStructured, 1}, {SceneKind::SemiStructured, 2}}) {
    const SimulatedCase c = noiseFreeCase(scene, seed);
    const EdgeMap edges(c.image, kEdgeMagnitude);
    const std::vector<Discontinuity> discontinuities = findDiscontinuities(c);
    const Agreement here = edgeAgreement(c, discontinuities, edges, c.T_camera_lidar);
    // Controls: a wrong extrinsic does not meet the measure by chance. Half a degree of yaw is 4.4 px.
    const Agreement half = edgeAgreement(c, discontinuities, edges, yawed(c.T_camera_lidar, 0.5));
    const Agreement one = edgeAgreement(c, discontinuities, edges, yawed(c.T_camera_lidar, 1.0));
    const std::string name = sceneKindName(scene) + " seed " + std::to_string(seed);
    std::printf("%s: %d of %d discontinuities on image edges (%.3f); with 0.5 deg of yaw %.3f, with 1 deg %.3f\n", name.c_str(),
                here.on_edge, here.tested, here.fraction(), half.fraction(), one.fraction());
    EXPECT_GE(here.tested, 8) << name;
    EXPECT_GT(here.fraction(), 0.6) << name;  // no scene far below the rest
    for (auto [sum, part] : {std::pair{&truth, here}, {&half_degree, half}, {&one_degree, one}})
      sum->tested += part.tested, sum->on_edge += part.on_edge;
  }
  std::printf("all: %d of %d (%.3f); with 0.5 deg of yaw %.3f, with 1 deg %.3f\n", truth.on_edge, truth.tested, truth.fraction(),
              half_degree.fraction(), one_degree.fraction());
  EXPECT_GT(truth.fraction(), 0.85);
  EXPECT_LT(half_degree.fraction(), 0.5 * truth.fraction());
  EXPECT_LT(one_degree.fraction(), 0.5 * truth.fraction());
}

}  // namespace
}  // namespace raves::sim
