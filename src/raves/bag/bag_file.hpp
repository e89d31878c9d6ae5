#pragma once
// Positioned reads from a recording file that report short reads as InputError naming the file (internal).
#include <cstdint>
#include <fstream>
#include <string>

namespace raves::bag_detail {

class BagFile {
 public:
  /// Throws InputError when the file is missing or unreadable.
  explicit BagFile(std::string path);
  const std::string& path() const { return path_; }
  std::uint64_t size() const { return size_; }
  /// `n` bytes at `offset`; `what` says what was expected there when the file ends first.
  std::string read(std::uint64_t offset, std::uint64_t n, const char* what);
  /// As read(), into `out` (reusing its storage).
  void readInto(std::string& out, std::uint64_t offset, std::uint64_t n, const char* what);

 private:
  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

}  // namespace raves::bag_detail
