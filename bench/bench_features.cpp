// Feature extraction timings: depth edges on a dense (1M points) and a sparse (HDL-64-like, ~120k) synthetic
// cloud, ring edges on the sweep, image edges on 1280x720 and 6000x4000 images.
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "../tests/features/synthetic_scan.hpp"
#include "raves/core/opencv_bridge.hpp"
#include "raves/features/depth_edges.hpp"
#include "raves/features/image_edges.hpp"
#include "raves/features/ring_edges.hpp"

namespace {

const raves::PointCloud& denseCloud() {
  static const raves::PointCloud cloud = raves::test::denseScan(raves::test::BoxScene{}, 1000000);
  return cloud;
}
const raves::PointCloud& sweep() {
  static const raves::PointCloud cloud =
      raves::test::spinningScan(raves::test::BoxScene{}, raves::test::hdl64Elevations(), 0.17f);
  return cloud;
}
raves::ImageU8 textured(int w, int h) {
  cv::Mat m(h, w, CV_8UC3);
  cv::RNG rng(1);
  rng.fill(m, cv::RNG::UNIFORM, 0, 30);
  for (int i = 0; i < 60; ++i) {
    const cv::Point a(rng.uniform(0, w), rng.uniform(0, h)), b(rng.uniform(0, w), rng.uniform(0, h));
    cv::rectangle(m, a, b, cv::Scalar::all(rng.uniform(40, 255)), cv::FILLED);
  }
  return raves::fromMat<std::uint8_t>(m);
}

void BM_DepthEdgesDense1M(benchmark::State& state) {
  const auto& cloud = denseCloud();
  std::size_t n = 0;
  for (auto _ : state) n = raves::extractDepthEdges(cloud).size();
  state.counters["edges"] = double(n);
}
void BM_DepthEdgesSweep(benchmark::State& state) {
  const auto& cloud = sweep();
  std::size_t n = 0;
  for (auto _ : state) n = raves::extractDepthEdges(cloud).size();
  state.counters["points"] = double(cloud.size());
  state.counters["edges"] = double(n);
}
void BM_RingEdgesSweep(benchmark::State& state) {
  const auto& cloud = sweep();
  std::size_t n = 0;
  for (auto _ : state) n = raves::extractRingEdges(cloud).edges.size();
  state.counters["edges"] = double(n);
}
void BM_ImageEdges(benchmark::State& state) {
  const auto image = textured(int(state.range(0)), int(state.range(1)));
  std::size_t n = 0;
  for (auto _ : state) n = raves::detectImageEdges(image).pixels.size();
  state.counters["edge_pixels"] = double(n);
}

BENCHMARK(BM_DepthEdgesDense1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepthEdgesSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RingEdgesSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImageEdges)->Args({1280, 720})->Args({6000, 4000})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
