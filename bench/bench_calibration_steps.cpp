// The refinement's hot paths: projecting a cloud through the camera, the correspondence search over image edge
// pixels (EdgeIndex nearest neighbours and local line fits), and one Gauss-Newton iteration of the optimiser
// over thousands of point-to-line factors (with the statistics optimise computes at its solution); and the
// search's and verification's: the edge-alignment score of a spinning sweep's edges at one pose.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "raves/calib/alignment_score.hpp"
#include "raves/calib/optimiser.hpp"
#include "raves/features/edge_index.hpp"
#include "raves/features/image_edges.hpp"
#include "raves/render/projection.hpp"

using namespace raves;

namespace {

const PinholeCamera& camera() {
  static const PinholeCamera c(1280, 720, 900, 900, 640, 360, {-0.1, 0.02, 0.0, 0.0, 0.0});
  return c;
}

// LiDAR x forward, camera z forward.
Eigen::Isometry3d lidarToCamera() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  T.translation() = Eigen::Vector3d(0.05, -0.1, 0.02);
  return T;
}

// Points in front of the LiDAR, 2..60 m, within +-60 degrees of azimuth and +-20 of elevation.
PointCloud frontCloud(std::size_t n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> az(-1.05f, 1.05f), el(-0.35f, 0.35f), range(2.0f, 60.0f);
  PointCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    const float a = az(rng), e = el(rng), r = range(rng);
    cloud.points.emplace_back(r * std::cos(e) * std::cos(a), r * std::cos(e) * std::sin(a), r * std::sin(e));
  }
  return cloud;
}

// Edge pixels along random line segments, as Canny gives them.
std::vector<Eigen::Vector2f> edgePixels(std::size_t n) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> x(0, 1280), y(0, 720), angle(0, 3.14159f);
  std::vector<Eigen::Vector2f> pixels;
  while (pixels.size() < n) {
    const Eigen::Vector2f start(x(rng), y(rng));
    const float a = angle(rng);
    for (int k = 0; k < 80 && pixels.size() < n; ++k) pixels.push_back(start + k * Eigen::Vector2f(std::cos(a), std::sin(a)));
  }
  return pixels;
}

void BM_ProjectCloud(benchmark::State& state) {
  const PointCloud cloud = frontCloud(std::size_t(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(projectCloud(cloud, camera(), lidarToCamera()));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ProjectCloud)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

void BM_EdgeIndexNearest(benchmark::State& state) {
  const EdgeIndex index(edgePixels(200'000));
  const auto queries = edgePixels(10'000);
  for (auto _ : state)
    for (const auto& q : queries) benchmark::DoNotOptimize(index.nearest(q + Eigen::Vector2f(1.5f, -0.7f), 5, 10.0f));
  state.SetItemsProcessed(state.iterations() * queries.size());
}
BENCHMARK(BM_EdgeIndexNearest)->Unit(benchmark::kMillisecond);

void BM_EdgeIndexFitLine(benchmark::State& state) {
  const EdgeIndex index(edgePixels(200'000));
  const auto queries = edgePixels(10'000);
  for (auto _ : state)
    for (const auto& q : queries) benchmark::DoNotOptimize(index.fitLine(q + Eigen::Vector2f(1.5f, -0.7f)));
  state.SetItemsProcessed(state.iterations() * queries.size());
}
BENCHMARK(BM_EdgeIndexFitLine)->Unit(benchmark::kMillisecond);

void BM_GaussNewtonIteration(benchmark::State& state) {
  // Line factors whose image lines pass through the true projections, seen from a slightly wrong start.
  const PointCloud cloud = frontCloud(std::size_t(state.range(0)));
  const Eigen::Isometry3d truth = lidarToCamera();
  FactorSet factors;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> angle(0, 3.14159);
  for (const auto& p : cloud.points) {
    const auto q = camera().project(truth * p.cast<double>());
    if (!q || !camera().inImage(*q)) continue;
    const double a = angle(rng);
    factors.lines.push_back({p.cast<double>(), *q, Eigen::Vector2d(std::cos(a), std::sin(a)), FeatureKind::DepthEdge});
  }
  Eigen::Isometry3d start = truth;
  start.linear() = Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY()).toRotationMatrix() * start.linear();
  OptimiserOptions options;
  options.max_iterations = 1;
  for (auto _ : state) benchmark::DoNotOptimize(optimise(factors, camera(), start, options));
  state.SetItemsProcessed(state.iterations() * factors.size());
}
BENCHMARK(BM_GaussNewtonIteration)->Arg(5'000)->Arg(50'000)->Unit(benchmark::kMillisecond);

void BM_AlignmentScore(benchmark::State& state) {
  // Edge points all around a spinning LiDAR (+-25 degrees of elevation, 2..60 m), most of them out of view.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> az(-3.14159f, 3.14159f), el(-0.44f, 0.44f), range(2.0f, 60.0f), unit(-1, 1);
  EdgeCloud edges;
  for (long i = 0; i < state.range(0); ++i) {
    const float a = az(rng), e = el(rng), r = range(rng);
    edges.points.emplace_back(r * std::cos(e) * std::cos(a), r * std::cos(e) * std::sin(a), r * std::sin(e));
    edges.directions.push_back(Eigen::Vector3f(unit(rng), unit(rng), unit(rng)).normalized());
  }
  ImageEdges image_edges;
  image_edges.width = camera().width();
  image_edges.height = camera().height();
  for (const auto& p : edgePixels(100'000)) image_edges.pixels.push_back({p, Eigen::Vector2f(0.6f, 0.8f), 1.0f});
  const AlignmentScorer scorer(image_edges, camera(), 0.75, 2.0);
  for (auto _ : state) benchmark::DoNotOptimize(scorer.score(edges, lidarToCamera()));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AlignmentScore)->Arg(20'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
