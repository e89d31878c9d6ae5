// Extraction of a large recording: generates a ROS 1 bag (default 2 GB: 64x1024-point clouds and 1024x768 mono8
// images, 10 Hz each) in the temporary directory, runs `raves-calib extract` on it as a child process and prints
// throughput and the child's peak resident memory, which must stay far below the bag's size. Everything it writes
// is deleted afterwards. Usage: bench_bag_extract [GIGABYTES] [none|lz4|bz2] [CLI...] (further raves-calib
// binaries, e.g. an older build, are measured on the same bag after this build's).
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bag_writers.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr std::uint32_t kCloudWidth = 1024, kCloudRings = 64, kImageWidth = 1024, kImageHeight = 768;

/// One 10 Hz frame: a cloud of x y z intensity (float32) on a sphere-ish pattern, and a textured image.
void addFrame(raves::test::Ros1BagWriter& writer, int frame, std::string& cloud, std::string& pixels) {
  const std::int64_t stamp = 1700000000LL * 1000000000LL + std::int64_t(frame) * 100000000;
  auto* p = reinterpret_cast<float*>(cloud.data());
  for (std::uint32_t r = 0; r < kCloudRings; ++r)
    for (std::uint32_t c = 0; c < kCloudWidth; ++c, p += 4) {
      const float range = 5.0f + float((r * 7 + c + std::uint32_t(frame)) % 400) * 0.1f;
      p[0] = range * float(c) / kCloudWidth;
      p[1] = range * (1.0f - float(c) / kCloudWidth);
      p[2] = float(r) * 0.05f - 1.0f;
      p[3] = float((r + c) % 256);
    }
  for (std::uint32_t y = 0; y < kImageHeight; ++y)
    for (std::uint32_t x = 0; x < kImageWidth; ++x) pixels[y * kImageWidth + x] = char((x / 8 + y / 8 + std::uint32_t(frame)) * 37);
  using raves::test::Wire;
  const std::vector<raves::test::TestField> fields = {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 12, 7}};
  writer.add({"/points", "sensor_msgs/PointCloud2", stamp,
              raves::test::pointCloud2(Wire::Ros1, stamp, kCloudWidth, kCloudRings, fields, 16, cloud)});
  writer.add({"/image", "sensor_msgs/Image", stamp + 30000000,
              raves::test::rawImage(Wire::Ros1, stamp + 30000000, kImageWidth, kImageHeight, "mono8", kImageWidth, pixels)});
  if (frame == 0) {
    const double K[9] = {800, 0, 512, 0, 800, 384, 0, 0, 1};
    writer.add({"/camera_info", "sensor_msgs/CameraInfo", stamp,
                raves::test::cameraInfo(Wire::Ros1, stamp, kImageWidth, kImageHeight, K, "plumb_bob", {0, 0, 0, 0, 0})});
  }
}

struct ChildRun {
  double wall_s = 0, cpu_s = 0;  ///< the machine may be shared: CPU time shows the work itself
  long peak_kb = 0;              ///< maximum resident set
};

/// Runs the shell command and measures it.
ChildRun runChild(const std::string& command) {
  const auto t = Clock::now();
  std::string shell_command = command;
  char sh[] = "sh", dash_c[] = "-c";
  char* args[] = {sh, dash_c, shell_command.data(), nullptr};
  pid_t pid = 0;
  int status = 0;
  rusage usage{};
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, args, environ) != 0 || wait4(pid, &status, 0, &usage) != pid ||
      !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "failed: %s\n", command.c_str());
    std::exit(1);
  }
  const auto seconds = [](const timeval& v) { return double(v.tv_sec) + 1e-6 * double(v.tv_usec); };
  return {since(t), seconds(usage.ru_utime) + seconds(usage.ru_stime), usage.ru_maxrss};
}

void report(const char* what, const ChildRun& run, double bag_mb) {
  std::printf("%s: %.1f s wall (%.0f MB/s of bag), %.1f s CPU (%.0f MB/s per CPU second), peak RSS %.0f MB\n", what,
              run.wall_s, bag_mb / run.wall_s, run.cpu_s, bag_mb / run.cpu_s, double(run.peak_kb) / 1024.0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const double gigabytes = argc > 1 ? std::atof(argv[1]) : 2.0;
  const std::string codec = argc > 2 && std::string(argv[2]) != "none" ? argv[2] : "";
  const auto dir = std::filesystem::temp_directory_path() / ("raves_bench_bag_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto bag = dir / "big.bag";
  const auto out = dir / "extracted";

  const std::size_t frame_bytes = kCloudWidth * kCloudRings * 16 + kImageWidth * kImageHeight;
  const int frames = int(gigabytes * 1e9 / double(frame_bytes));
  std::string cloud(kCloudWidth * kCloudRings * 16, '\0'), pixels(kImageWidth * kImageHeight, '\0');
  auto t = Clock::now();
  {
    raves::test::Ros1BagWriter writer(bag, codec, 4 << 20);
    for (int f = 0; f < frames; ++f) addFrame(writer, f, cloud, pixels);
    writer.close();
  }
  const double write_s = since(t);
  const double bag_mb = double(std::filesystem::file_size(bag)) * 1e-6;
  std::printf("generated %s: %.0f MB, %d frames (cloud %u points + %ux%u image each), %s chunks, in %.1f s (%.0f MB/s)\n",
              bag.c_str(), bag_mb, frames, kCloudWidth * kCloudRings, kImageWidth, kImageHeight,
              codec.empty() ? "uncompressed" : codec.c_str(), write_s, bag_mb / write_s);

  std::fflush(stdout);
  report("reading the file (cat)", runChild("cat '" + bag.string() + "' > /dev/null"), bag_mb);
  // Writing as much as the bag into the page cache: on a virtual machine that costs far more than reading it.
  report("copying the file (cp)", runChild("cp '" + bag.string() + "' '" + bag.string() + ".copy'"), bag_mb);
  std::filesystem::remove(bag.string() + ".copy");
  std::vector<std::string> clis = {RAVES_CLI_PATH};
  for (int i = 3; i < argc; ++i) clis.push_back(argv[i]);
  for (const std::string& cli : clis) {
    std::printf("%s:\n", cli.c_str());
    report("  info", runChild("'" + cli + "' info '" + bag.string() + "' > /dev/null"), bag_mb);
    report("  extract clouds only (PCD)",
           runChild("'" + cli + "' -q extract --bag '" + bag.string() + "' --out '" + out.string() + "_points' --topics /points"),
           bag_mb);
    std::filesystem::remove_all(out.string() + "_points");
    report("  extract all (PCD + PNG + camera.yaml)",
           runChild("'" + cli + "' -q extract --bag '" + bag.string() + "' --out '" + out.string() + "'"), bag_mb);
    std::uintmax_t written = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(out))
      if (e.is_regular_file()) written += e.file_size();
    std::printf("  written: %.0f MB\n", double(written) * 1e-6);
    std::filesystem::remove_all(out);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
