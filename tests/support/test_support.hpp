#pragma once
// Helpers shared by the test programs: where the real data lives, and scratch directories.
#include <filesystem>
#include <optional>
#include <string>

namespace raves::test {

/// ../shared/data beside the repository, or nothing when it is absent (tests that need it then skip).
std::optional<std::filesystem::path> sharedData();

/// A fresh, empty directory under the system's temporary directory, unique to the calling test.
std::filesystem::path scratchDir();

/// The built raves-calib executable (for end-to-end tests of the command line).
std::filesystem::path cliPath();

struct CliRun {
  int exit_code;
  std::string output;  ///< stdout and stderr
};

/// Runs the built raves-calib with `args` (a shell command line) and waits for it.
CliRun runCli(const std::string& args);

}  // namespace raves::test

/// Skips the current test when ../shared/data is absent; otherwise binds `dir` to it.
#define RAVES_REQUIRE_SHARED_DATA(dir)                                     \
  const auto dir##_optional = ::raves::test::sharedData();                 \
  if (!dir##_optional) GTEST_SKIP() << "../shared/data is absent: skipped"; \
  const std::filesystem::path dir = *dir##_optional
