#pragma once
// Runs the raves-calib command line as a child process and measures it: wall time, and peak resident memory
// from the child's own resource usage (wait4), so the benchmark's memory does not count.
#include <string>
#include <vector>

namespace raves::bench {

struct ChildRun {
  int exit_code = -1;
  double seconds = 0.0;
  double peak_mb = 0.0;  ///< maximum resident set size of the child
};

/// Runs `arguments` (arguments[0] the program) with stdout and stderr appended to `log_path`.
ChildRun runChild(const std::vector<std::string>& arguments, const std::string& log_path);

/// The raves-calib built with this benchmark, or RAVES_CLI when set.
std::string cliPath();

}  // namespace raves::bench
