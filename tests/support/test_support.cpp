#include "test_support.hpp"

#include <gtest/gtest.h>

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

}  // namespace raves::test
