// Simulation speed. The target is a 1-million-point Livox Avia cloud with a 24-megapixel image, written to
// disk; the stages (scene, acceleration structure, image, cloud, files) are timed apart to show where it goes.
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <filesystem>

#include "raves/sim/case_writer.hpp"
#include "raves/sim/lidar_sim.hpp"
#include "raves/sim/mounting.hpp"
#include "raves/sim/simulation.hpp"

namespace {

using namespace raves::sim;

SimulationOptions target(SceneKind scene) {
  SimulationOptions o;
  o.scene = scene;
  o.lidar = LidarKind::LivoxAvia;
  o.camera = CameraKind::Fullframe;    // 6000 x 4000
  o.integration_s = 1.0e6 / 240000.0;  // 1 million firings
  o.seed = 1;
  return o;
}

// CPU seconds of the whole process (all threads): on a shared machine wall time says little, and the
// benchmark's own CPU time counts the main thread only.
double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Runs `body` once per iteration and reports its process CPU time per iteration.
template <typename Body>
void timed(benchmark::State& state, Body body) {
  const double start = processCpuSeconds();
  for (auto _ : state) body();
  state.counters["process_cpu_s"] = (processCpuSeconds() - start) / double(state.iterations());
}

// The static rig of simulate() with the default mounting: its scene, and the camera and LiDAR poses.
struct Stage {
  explicit Stage(const SimulationOptions& o) : generated(generateScene(o.scene, o.seed)) {
    T_world_lidar = Trajectory(MotionKind::Static, generated.rig_height, o.seed).pose(0.0);
    T_world_camera = T_world_lidar * defaultMounting().inverse();
  }
  GeneratedScene generated;
  Eigen::Isometry3d T_world_lidar, T_world_camera;
};

void BM_Scene(benchmark::State& state) {
  const SimulationOptions o = target(SceneKind(state.range(0)));
  timed(state, [&] { benchmark::DoNotOptimize(generateScene(o.scene, o.seed).scene.primitives.data()); });
}

void BM_RayCasterBuild(benchmark::State& state) {
  const Stage stage(target(SceneKind(state.range(0))));
  timed(state, [&] {
    const RayCaster caster(stage.generated.scene);
    benchmark::DoNotOptimize(&caster);
  });
  state.counters["primitives"] = double(stage.generated.scene.primitives.size());
}

void BM_Image24MP(benchmark::State& state) {
  const Stage stage(target(SceneKind(state.range(0))));
  const RayCaster caster(stage.generated.scene);
  const auto camera = makeCamera(CameraKind::Fullframe);
  CameraSimOptions options;
  options.seed = 1;
  timed(state, [&] { benchmark::DoNotOptimize(renderImage(caster, *camera, stage.T_world_camera, options).data.data()); });
  state.counters["pixels"] = double(camera->width()) * camera->height();
}

void BM_LidarMillionFirings(benchmark::State& state) {
  const SimulationOptions o = target(SceneKind(state.range(0)));
  const Stage stage(o);
  const RayCaster caster(stage.generated.scene);
  const LidarModel model = lidarModel(o.lidar);
  const auto pose = [&](double) { return stage.T_world_lidar; };
  std::size_t points = 0;
  timed(state, [&] { points = simulateLidar(caster, model, pose, 0.0, o.integration_s, 0.0, LidarSimOptions{}).size(); });
  state.counters["points"] = double(points);
}

void BM_SimulateWhole(benchmark::State& state) {
  const SimulationOptions o = target(SceneKind(state.range(0)));
  std::size_t points = 0;
  timed(state, [&] {
    const SimulatedCase c = simulate(o);
    points = c.clouds[0].size();
    benchmark::DoNotOptimize(c.image.data.data());
  });
  state.counters["points"] = double(points);
}

void BM_WriteCase(benchmark::State& state) {
  const SimulatedCase c = simulate(target(SceneKind(state.range(0))));
  const auto dir = std::filesystem::temp_directory_path() / "raves_bench_simulate";
  timed(state, [&] { writeSimulatedCase(c, dir); });
  std::filesystem::remove_all(dir);
}

// Indoor (a closed room: nearly every firing returns, two or three shadowed lights) and outdoor (sun, sky).
void scenes(benchmark::internal::Benchmark* b) {
  b->Arg(int(SceneKind::Indoor))->Arg(int(SceneKind::Outdoor))->Unit(benchmark::kSecond)->Iterations(1);
}
BENCHMARK(BM_Scene)->Apply(scenes);
BENCHMARK(BM_RayCasterBuild)->Apply(scenes);
BENCHMARK(BM_Image24MP)->Apply(scenes);
BENCHMARK(BM_LidarMillionFirings)->Apply(scenes);
BENCHMARK(BM_SimulateWhole)->Apply(scenes);
BENCHMARK(BM_WriteCase)->Apply(scenes);

}  // namespace

BENCHMARK_MAIN();
