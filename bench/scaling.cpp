// How the cost of `raves-calib calibrate` grows with input: wall time and peak memory of the command for clouds
// of 100 thousand to 10 million points (at 1 megapixel) and for images of 1 to 24 megapixels (at 1 million
// points). One simulated outdoor scene (Livox-like, default mounting) per image size; the cloud is subsampled,
// or replicated with 3 mm jitter, to each size, so only the amount of data changes.
// Usage: scaling [--short] [--work DIR]   (--short: 100k and 300k points at 1 MP, for CI)
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "raves/io/point_cloud_io.hpp"

namespace fs = std::filesystem;
using raves::bench::runChild;

namespace {

// A pinhole 16:9 image of about `megapixels`.
int widthFor(double megapixels) { return int(std::lround(std::sqrt(megapixels * 1e6 * 16.0 / 9.0))); }

fs::path simulateScene(double megapixels, const fs::path& work) {
  const fs::path dir = work / ("scene_" + std::to_string(widthFor(megapixels)));
  if (fs::exists(dir / "cloud.pcd")) return dir;
  fs::create_directories(dir);
  runChild({raves::bench::cliPath(), "--quiet", "simulate", "--seed", "7", "--scene", "outdoor", "--lidar",
            "livox-avia", "--integration", "2", "--width", std::to_string(widthFor(megapixels)), "--out",
            dir.string()},
           (dir / "simulate.log").string());
  return dir;
}

raves::PointCloud resized(const raves::PointCloud& base, std::size_t n) {
  raves::PointCloud out;
  std::mt19937 rng(11);
  std::normal_distribution<float> jitter(0.0f, 0.003f);
  out.points.reserve(n);
  if (base.hasIntensity()) out.intensity.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Subsampling walks the base evenly; replication cycles through it with jitter after the first copy.
    const std::size_t k = n <= base.size() ? i * base.size() / n : i % base.size();
    Eigen::Vector3f p = base.points[k];
    if (i >= base.size()) p += Eigen::Vector3f(jitter(rng), jitter(rng), jitter(rng));
    out.points.push_back(p);
    if (base.hasIntensity()) out.intensity.push_back(base.intensity[k]);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bool short_mode = false;
  fs::path work = fs::temp_directory_path() / ("raves_scaling_" + std::to_string(getpid()));
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--short") short_mode = true;
    else if (a == "--work" && i + 1 < argc) work = argv[++i];
    else {
      std::fprintf(stderr, "usage: scaling [--short] [--work DIR]\n");
      return 2;
    }
  }
  struct Size {
    std::size_t points;
    double megapixels;
  };
  std::vector<Size> sizes;
  if (short_mode) {
    sizes = {{100'000, 1}, {300'000, 1}};
  } else {
    for (std::size_t n : {100'000, 300'000, 1'000'000, 3'000'000, 10'000'000}) sizes.push_back({n, 1});
    sizes.push_back({1'000'000, 6});
    sizes.push_back({1'000'000, 24});
  }
  bool crashed = false;
  std::printf("%10s %8s %9s %9s %8s  %s\n", "points", "MP", "image", "time_s", "peak_MB", "status");
  for (const auto& size : sizes) {
    const fs::path scene = simulateScene(size.megapixels, work);
    if (!fs::exists(scene / "cloud.pcd")) {
      std::printf("%10zu %8.1f simulation failed (see %s)\n", size.points, size.megapixels, scene.c_str());
      crashed = true;
      continue;
    }
    const fs::path cloud = scene / ("cloud_" + std::to_string(size.points) + ".pcd");
    raves::writePcd(cloud, resized(raves::readPointCloud(scene / "cloud.pcd"), size.points));
    const fs::path out = scene / ("calibration_" + std::to_string(size.points));
    const auto run = runChild({raves::bench::cliPath(), "--quiet", "calibrate", "--cloud", cloud.string(), "--image",
                               (scene / "image.png").string(), "--camera", (scene / "camera.yaml").string(), "--out",
                               out.string()},
                              (scene / "calibrate.log").string());
    fs::remove(cloud);
    crashed |= !fs::exists(out / "calibration.json");
    const int width = widthFor(size.megapixels);
    std::printf("%10zu %8.1f %4dx%-4d %9.1f %8.0f  %s\n", size.points, size.megapixels, width, width * 9 / 16,
                run.seconds, run.peak_mb,
                fs::exists(out / "calibration.json") ? (run.exit_code == 0 ? "ok" : "reported failed") : "no result");
    std::fflush(stdout);
  }
  std::printf("(work files in %s)\n", work.string().c_str());
  return crashed ? 1 : 0;
}
