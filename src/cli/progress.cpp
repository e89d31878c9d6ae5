#include "progress.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>

namespace raves::cli {

Progress::Progress()
    : terminal_(isatty(fileno(stderr)) != 0), enabled_(spdlog::get_level() <= spdlog::level::info) {}

void Progress::update(const std::string& stage, double fraction) {
  if (!enabled_) return;
  const int percent = int(fraction * 100);
  if (terminal_) {
    if (stage == stage_ && percent == last_percent_) return;
    std::fprintf(stderr, "\r  %-12s %3d%%", stage.c_str(), percent);
    std::fflush(stderr);
  } else if (stage != stage_) {
    std::fprintf(stderr, "  %s ...\n", stage.c_str());
  }
  stage_ = stage;
  last_percent_ = percent;
}

void Progress::finish() {
  if (enabled_ && terminal_ && !stage_.empty()) std::fprintf(stderr, "\r%30s\r", "");
  stage_.clear();
}

}  // namespace raves::cli
