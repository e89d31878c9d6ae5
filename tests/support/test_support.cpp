#include "test_support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>

namespace raves::test {

std::optional<std::filesystem::path> sharedData() {
  const char* env = std::getenv("RAVES_SHARED_DATA");
  const std::filesystem::path dir = env ? env : RAVES_SHARED_DATA_DIR;
  if (std::filesystem::exists(dir / "cases.json")) return dir;
  return std::nullopt;
}

std::filesystem::path scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "raves";
  for (char& c : name)
    if (c == '/') c = '_';
  const auto dir = std::filesystem::temp_directory_path() / "raves-tests" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path cliPath() {
  const char* env = std::getenv("RAVES_CLI");
  return env ? env : RAVES_CLI_PATH;
}

CliRun runCli(const std::string& args) {
  std::string command = "\"";  // appended piecewise: GCC 12 warns falsely about a chained concatenation here
  command.append(cliPath().string()).append("\" ").append(args).append(" 2>&1");
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) out.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace raves::test
