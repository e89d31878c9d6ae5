// Simulation speed: the performance target is a 1-million-point Livox Avia cloud with a 24-megapixel image.
#include <benchmark/benchmark.h>

#include "raves/sim/simulation.hpp"

namespace {

void BM_SimulateLivoxMillionPointsFullFrame(benchmark::State& state) {
  raves::sim::SimulationOptions o;
  o.scene = raves::sim::SceneKind::Indoor;  // a closed room: nearly every firing returns
  o.lidar = raves::sim::LidarKind::LivoxAvia;
  o.camera = raves::sim::CameraKind::Fullframe;  // 6000 x 4000
  o.integration_s = 1.0e6 / 240000.0;  // 1 million firings
  o.seed = 1;
  std::size_t points = 0;
  for (auto _ : state) {
    const auto c = raves::sim::simulate(o);
    points = c.clouds[0].size();
    benchmark::DoNotOptimize(c.image.data.data());
  }
  state.counters["points"] = double(points);
}
BENCHMARK(BM_SimulateLivoxMillionPointsFullFrame)->Unit(benchmark::kSecond)->Iterations(1);

void BM_SimulateOutdoorVlp16Pinhole(benchmark::State& state) {
  raves::sim::SimulationOptions o;
  o.lidar = raves::sim::LidarKind::Vlp16;
  o.seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(raves::sim::simulate(o).image.data.data());
}
BENCHMARK(BM_SimulateOutdoorVlp16Pinhole)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
