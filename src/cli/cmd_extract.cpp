// raves-calib extract: a recording's clouds, images and camera_info as the files the other commands read.
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>

#include "commands.hpp"
#include "raves/bag/bag_reader.hpp"
#include "raves/bag/extract.hpp"

namespace raves::cli {

namespace {

struct ExtractArgs {
  std::string bag, out;
  std::vector<std::string> topics;
  double start = 0.0;
  std::optional<double> duration;
};

void run(const ExtractArgs& args) {
  const auto began = std::chrono::steady_clock::now();
  const auto bag = openBag(args.bag);
  ExtractOptions options;
  options.out = args.out;
  options.topics = args.topics;
  options.window = {args.start, args.duration};
  const ExtractSummary summary = extractBag(*bag, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  spdlog::info("{} messages ({:.1f} MB) written to {} in {:.1f} s; see {}/manifest.json", summary.messages,
               double(summary.message_bytes) * 1e-6, args.out, seconds, args.out);
}

}  // namespace

void addExtractCommand(CLI::App& app) {
  auto args = std::make_shared<ExtractArgs>();
  auto* cmd = app.add_subcommand("extract", "Write a ROS 1 / ROS 2 / MCAP recording's clouds (PCD), images (PNG) and "
                                            "camera_info (camera.yaml), with manifest.json");
  cmd->add_option("--bag", args->bag, "Recording: ROS 1 .bag, ROS 2 bag directory or .db3, or .mcap")->required();
  cmd->add_option("--out", args->out, "Output directory (one folder per topic, and manifest.json)")->required();
  cmd->add_option("--topics", args->topics, "Topics to extract (default: every point cloud, image and camera_info topic)");
  cmd->add_option("--start", args->start, "Seconds after the recording's first message")->capture_default_str();
  cmd->add_option("--duration", args->duration, "Seconds to extract (default: to the end)");
  cmd->callback([args] { run(*args); });
}

}  // namespace raves::cli
