// Rendering throughput: the LiDAR image (z-buffer + pixel-to-points map) and the overlay, for 100k and 1M
// points of a synthetic spinning-LiDAR sweep, through a 1280x720 pinhole and a 2048x1024 equirectangular camera.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>

#include "raves/render/lidar_image.hpp"
#include "raves/render/overlay.hpp"
#include "raves/render/virtual_camera.hpp"

using namespace raves;

namespace {

// A 360-degree sweep, 40 degrees tall, ranges 2..80 m, intensity 0..255.
const PointCloud& sweep(std::size_t n) {
  static std::map<std::size_t, PointCloud> clouds;
  auto& cloud = clouds[n];
  if (cloud.empty()) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> azimuth(-3.14159f, 3.14159f), elevation(-0.44f, 0.26f), range(2.0f, 80.0f),
        intensity(0.0f, 255.0f);
    for (std::size_t i = 0; i < n; ++i) {
      const float a = azimuth(rng), e = elevation(rng), r = range(rng);
      cloud.points.emplace_back(r * std::cos(e) * std::cos(a), r * std::cos(e) * std::sin(a), r * std::sin(e));
      cloud.intensity.push_back(intensity(rng));
    }
  }
  return cloud;
}

VirtualCamera view(int kind) {
  return kind == 0 ? virtualPinhole(Eigen::Vector3d::UnitX(), 90.0, 1280, 720) : virtualEquirectangular(2048);
}

void setLabel(benchmark::State& state) {
  state.SetLabel(state.range(1) == 0 ? "pinhole 1280x720" : "equirectangular 2048x1024");
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_RenderLidarImage(benchmark::State& state) {
  const PointCloud& cloud = sweep(std::size_t(state.range(0)));
  const VirtualCamera v = view(int(state.range(1)));
  LidarImageOptions options;
  options.splat_radius = 1;
  for (auto _ : state) benchmark::DoNotOptimize(renderLidarImage(cloud, *v.camera, v.T_camera_lidar, options));
  setLabel(state);
}

void BM_Overlay(benchmark::State& state) {
  const PointCloud& cloud = sweep(std::size_t(state.range(0)));
  const VirtualCamera v = view(int(state.range(1)));
  const ImageU8 image(v.camera->width(), v.camera->height(), 3, 90);
  for (auto _ : state) benchmark::DoNotOptimize(drawOverlay(image, cloud, *v.camera, v.T_camera_lidar));
  setLabel(state);
}

}  // namespace

BENCHMARK(BM_RenderLidarImage)->ArgsProduct({{100000, 1000000}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Overlay)->ArgsProduct({{100000, 1000000}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
