// Image edges, line segments and the edge KD-tree on a synthetic rotated rectangle.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "raves/core/opencv_bridge.hpp"
#include "raves/features/edge_index.hpp"
#include "raves/features/image_edges.hpp"
#include "raves/features/line_segments.hpp"

namespace raves {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A dark rotated rectangle on a bright background, drawn anti-aliased with sub-pixel vertices.
struct RectangleImage {
  ImageU8 image;
  std::array<Eigen::Vector2f, 4> corners;  // counter-clockwise in image coordinates (y down)
};

RectangleImage makeRectangle(int width, int height, int channels, double angle_deg, double noise_sigma = 0.0) {
  RectangleImage r;
  const Eigen::Vector2f c(width * 0.5f + 0.3f, height * 0.5f - 0.2f);
  const float hw = width * 0.28f, hh = height * 0.22f, a = float(angle_deg * kPi / 180.0);
  const Eigen::Vector2f u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  r.corners = {c - hw * u - hh * v, c + hw * u - hh * v, c + hw * u + hh * v, c - hw * u + hh * v};
  // Supersampled 8x without anti-aliasing, then area-averaged: exact coverage (OpenCV's LINE_AA polygons are
  // inflated by most of a pixel). Pixel centres are at integer coordinates, so p maps to (p + 0.5) * S - 0.5.
  constexpr int kS = 8, kShift = 4;
  cv::Mat fine(height * kS, width * kS, CV_8UC(channels), cv::Scalar::all(190));
  std::vector<cv::Point> poly;
  for (const auto& p : r.corners)
    poly.emplace_back(int(std::lround(((p.x() + 0.5f) * kS - 0.5f) * (1 << kShift))),
                      int(std::lround(((p.y() + 0.5f) * kS - 0.5f) * (1 << kShift))));
  cv::fillPoly(fine, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar::all(60), cv::LINE_8, kShift);
  cv::Mat m;
  cv::resize(fine, m, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  if (noise_sigma > 0) {
    cv::Mat noise(m.size(), CV_32FC(channels));
    cv::RNG rng(7);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma);
    cv::Mat f;
    m.convertTo(f, CV_32F);
    f += noise;
    f.convertTo(m, CV_8U);
  }
  r.image = fromMat<std::uint8_t>(m);
  return r;
}

// Distance from p to side i (a -> b) and the side's outward unit normal.
struct Side {
  Eigen::Vector2f a, b;
  Eigen::Vector2f dir() const { return (b - a).normalized(); }
  float distance(const Eigen::Vector2f& p) const {
    const float t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0f, 1.0f);
    return (p - (a + t * (b - a))).norm();
  }
  float along(const Eigen::Vector2f& p) const { return (p - a).dot(dir()); }
};

std::array<Side, 4> sides(const RectangleImage& r) {
  std::array<Side, 4> s;
  for (int i = 0; i < 4; ++i) s[i] = {r.corners[i], r.corners[(i + 1) % 4]};
  return s;
}

Eigen::Vector2f centroid(const RectangleImage& r) {
  return 0.25f * (r.corners[0] + r.corners[1] + r.corners[2] + r.corners[3]);
}

TEST(ImageEdges, RotatedRectangleEdgesLieOnTheBoundaryWithCorrectNormals) {
  for (int channels : {1, 3}) {
    const auto rect = makeRectangle(640, 480, channels, 23.0, 2.0);
    const auto edges = detectImageEdges(rect.image);
    const auto ss = sides(rect);
    double perimeter = 0;
    for (const auto& s : ss) perimeter += (s.b - s.a).norm();
    // One edge pixel per pixel of boundary, roughly (diagonal steps make it fewer).
    EXPECT_GT(edges.pixels.size(), 0.6 * perimeter);
    EXPECT_LT(edges.pixels.size(), 1.3 * perimeter);
    int checked = 0, far = 0, badNormal = 0;
    const Eigen::Vector2f c = centroid(rect);
    for (const auto& e : edges.pixels) {
      int best = 0;
      for (int i = 1; i < 4; ++i)
        if (ss[i].distance(e.position) < ss[best].distance(e.position)) best = i;
      const auto& s = ss[best];
      const float t = s.along(e.position);
      if (t < 6.0f || t > (s.b - s.a).norm() - 6.0f) continue;  // corners round off
      ++checked;
      if (s.distance(e.position) > 1.0f) ++far;
      // The gradient runs from the dark inside to the bright outside: the outward normal.
      Eigen::Vector2f outward(s.dir().y(), -s.dir().x());
      if (outward.dot(s.a - c) < 0) outward = -outward;
      if (e.normal.dot(outward) < std::cos(5.0 * kPi / 180.0)) ++badNormal;
    }
    EXPECT_GT(checked, 0.5 * perimeter);
    EXPECT_EQ(far, 0) << "channels " << channels;
    EXPECT_LE(badNormal, checked / 100) << "channels " << channels;
  }
}

TEST(ImageEdges, SubpixelRefinementIsCloserThanPixelCentres) {
  const auto rect = makeRectangle(640, 480, 1, 11.0);
  ImageEdgeOptions coarse;
  coarse.subpixel = false;
  const auto a = detectImageEdges(rect.image, coarse), b = detectImageEdges(rect.image);
  const auto ss = sides(rect);
  auto meanError = [&](const ImageEdges& edges) {
    double sum = 0;
    int n = 0;
    for (const auto& e : edges.pixels) {
      float d = 1e9f;
      for (const auto& s : ss) d = std::min(d, s.distance(e.position));
      sum += d;
      ++n;
    }
    return sum / std::max(1, n);
  };
  EXPECT_LT(meanError(b), 0.3);
  EXPECT_LT(meanError(b), meanError(a));
}

TEST(ImageEdges, FlatNoisyImageHasFewEdgesAndChainFilterRemovesSpeckle) {
  cv::Mat m(240, 320, CV_8U, cv::Scalar(128));
  cv::Mat noise(m.size(), CV_32F);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 3.0);
  cv::Mat f;
  m.convertTo(f, CV_32F);
  f += noise;
  f.convertTo(m, CV_8U);
  // A few isolated specks: short chains the length filter removes.
  for (int i = 0; i < 20; ++i) cv::circle(m, cv::Point(20 + 14 * i, 120), 1, cv::Scalar(255), cv::FILLED);
  const auto img = fromMat<std::uint8_t>(m);
  const auto filtered = detectImageEdges(img);
  EXPECT_LT(filtered.pixels.size(), 20u);
  ImageEdgeOptions all;
  all.min_chain_pixels = 0;
  EXPECT_GT(detectImageEdges(img, all).pixels.size(), filtered.pixels.size() + 50);
}

TEST(ImageEdges, RejectsEmptyImage) {
  EXPECT_THROW(detectImageEdges(ImageU8{}), std::invalid_argument);
  EXPECT_THROW(detectImageEdges(ImageU8(4, 4, 2)), std::invalid_argument);
}

TEST(EdgeDistanceTransform, MatchesBruteForceNearestEdge) {
  const auto rect = makeRectangle(200, 150, 1, 31.0);
  const auto edges = detectImageEdges(rect.image);
  ASSERT_FALSE(edges.pixels.empty());
  const auto map = edgeDistanceTransform(edges);
  std::mt19937 gen(1);
  std::uniform_int_distribution<int> ux(0, 199), uy(0, 149);
  for (int trial = 0; trial < 200; ++trial) {
    const int x = ux(gen), y = uy(gen);
    double best = 1e9;
    for (const auto& e : edges.pixels) best = std::min(best, std::hypot(double(e.x - x), double(e.y - y)));
    EXPECT_NEAR(map.distance.at(x, y), best, 0.1 * best + 0.05);
    const int idx = map.nearestAt(x, y);
    ASSERT_GE(idx, 0);
    const auto& e = edges.pixels[idx];
    EXPECT_NEAR(std::hypot(double(e.x - x), double(e.y - y)), best, 0.1 * best + 1.0);
  }
  for (const auto& e : edges.pixels) EXPECT_EQ(map.distance.at(e.x, e.y), 0.0f);
}

TEST(LineSegments, FindsTheFourSidesOfARectangle) {
  const auto rect = makeRectangle(640, 480, 3, 17.0, 1.0);
  for (bool merge : {false, true}) {
    LineSegmentOptions options;
    options.merge_collinear = merge;
    const auto segments = detectLineSegments(rect.image, options);
    ASSERT_FALSE(segments.empty());
    for (const auto& s : sides(rect)) {
      const float sideLength = (s.b - s.a).norm();
      float covered = 0;
      for (const auto& seg : segments) {
        if (std::abs(seg.direction().dot(s.dir())) < std::cos(2.0 * kPi / 180.0)) continue;
        if (s.distance(seg.a) > 1.5f || s.distance(seg.b) > 1.5f) continue;
        covered += seg.length();
        EXPECT_NEAR(std::abs(seg.normal().dot(Eigen::Vector2f(-s.dir().y(), s.dir().x()))), 1.0f, 1e-3f);
      }
      EXPECT_GT(covered, 0.7f * sideLength) << "merge " << merge;
    }
    for (std::size_t i = 1; i < segments.size(); ++i) EXPECT_GE(segments[i - 1].length(), segments[i].length());
  }
}

TEST(LineSegments, MergesCollinearFragments) {
  std::vector<LineSegment2D> frags = {{{0, 0}, {40, 1}}, {{45, 1.1f}, {90, 2.3f}}, {{0, 30}, {40, 30}}};
  const auto merged = mergeCollinearSegments(frags, 3.0f, 1.5f, 10.0f);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_NEAR(merged[0].length(), 90.0f, 1.0f);
  const LineSegment2D s{{10, 20}, {10, 40}};
  EXPECT_NEAR(s.normal().x(), -1.0f, 1e-6f);
  EXPECT_NEAR(s.distanceToSegment({13, 50}), std::hypot(3.0f, 10.0f), 1e-4f);
  EXPECT_NEAR(s.midpoint().y(), 30.0f, 1e-6f);
}

TEST(EdgeIndex, NearestMatchesBruteForce) {
  std::mt19937 gen(5);
  std::uniform_real_distribution<float> u(0, 100);
  std::vector<Eigen::Vector2f> pts(500);
  for (auto& p : pts) p = {u(gen), u(gen)};
  const EdgeIndex index(pts);
  ASSERT_EQ(index.size(), 500u);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector2f q(u(gen), u(gen));
    std::vector<float> d;
    for (const auto& p : pts) d.push_back((p - q).norm());
    std::sort(d.begin(), d.end());
    const auto nn = index.nearest(q, 5);
    ASSERT_EQ(nn.size(), 5u);
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(nn[i].distance, d[i], 1e-4f);
    const auto in = index.within(q, 8.0f);
    EXPECT_EQ(in.size(), std::size_t(std::count_if(d.begin(), d.end(), [](float x) { return x <= 8.0f; })));
    const auto limited = index.nearest(q, 5, 3.0f);
    for (const auto& n : limited) EXPECT_LE(n.distance, 3.0f);
  }
  EXPECT_TRUE(EdgeIndex(std::vector<Eigen::Vector2f>{}).nearest({0, 0}, 3).empty());
}

TEST(EdgeIndex, FitsTheLocalLineNormal) {
  const float a = float(30.0 * kPi / 180.0);
  const Eigen::Vector2f dir(std::cos(a), std::sin(a)), normal(-std::sin(a), std::cos(a)), origin(50, 40);
  std::mt19937 gen(2);
  std::normal_distribution<float> noise(0.0f, 0.1f);
  std::vector<Eigen::Vector2f> pts;
  for (int i = -40; i <= 40; ++i) pts.push_back(origin + float(i) * dir + noise(gen) * normal);
  // A second line at right angles far away, and the corner of both near (0, 0) offset.
  for (int i = 0; i < 30; ++i) pts.push_back(Eigen::Vector2f(150, 150) + float(i) * Eigen::Vector2f(1, 0));
  for (int i = 1; i < 30; ++i) pts.push_back(Eigen::Vector2f(150, 150) + float(i) * Eigen::Vector2f(0, 1));
  const EdgeIndex index(pts);
  const auto line = index.fitLine(origin + 5.0f * dir + 3.0f * normal);
  ASSERT_TRUE(line.has_value());
  EXPECT_GT(std::abs(line->normal.dot(normal)), std::cos(3.0 * kPi / 180.0));
  EXPECT_NEAR(std::abs(line->signedDistance(origin + 5.0f * dir + 3.0f * normal)), 3.0f, 0.2f);
  EXPECT_LT(line->rms, 0.3f);
  EXPECT_GT(line->linearity, 0.95f);
  EXPECT_EQ(line->count, 5);
  // At the corner of the right angle the neighbours are not on one line.
  EdgeLineFitOptions corner;
  corner.k = 9;
  EXPECT_FALSE(index.fitLine({150.5f, 150.5f}, corner).has_value());
  // Too far from any edge.
  EXPECT_FALSE(index.fitLine({0, 200}).has_value());
}

TEST(EdgeIndex, AssociatesWithDetectedImageEdges) {
  const auto rect = makeRectangle(640, 480, 1, 23.0);
  const auto edges = detectImageEdges(rect.image);
  const EdgeIndex index(edges);
  const auto ss = sides(rect);
  const Eigen::Vector2f midpoint = 0.5f * (ss[1].a + ss[1].b);
  const Eigen::Vector2f n(-ss[1].dir().y(), ss[1].dir().x());
  const auto line = index.fitLine(midpoint + 2.0f * n);
  ASSERT_TRUE(line.has_value());
  EXPECT_GT(std::abs(line->normal.dot(n)), std::cos(3.0 * kPi / 180.0));
  EXPECT_NEAR(std::abs(line->signedDistance(midpoint + 2.0f * n)), 2.0f, 0.5f);
}

}  // namespace
}  // namespace raves
