#include "raves/bag/bag_file.hpp"

#include <filesystem>

#include "raves/core/error.hpp"

namespace raves::bag_detail {

BagFile::BagFile(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path_, ec)) throw InputError(path_, "no such file");
  size_ = std::filesystem::file_size(path_, ec);
  in_.open(path_, std::ios::binary);
  if (ec || !in_) throw InputError(path_, "cannot open the file");
}

std::string BagFile::read(std::uint64_t offset, std::uint64_t n, const char* what) {
  std::string out;
  readInto(out, offset, n, what);
  return out;
}

void BagFile::readInto(std::string& out, std::uint64_t offset, std::uint64_t n, const char* what) {
  // Checked against the size first, so that a corrupt length never allocates more than the file holds.
  if (offset > size_ || n > size_ - offset)
    throw InputError(path_, std::string("truncated: the file ends inside ") + what + " at byte " + std::to_string(offset));
  out.resize(n);
  in_.clear();
  in_.seekg(std::streamoff(offset));
  in_.read(out.data(), std::streamsize(n));
  if (std::uint64_t(in_.gcount()) != n) throw InputError(path_, std::string("cannot read ") + what);
}

}  // namespace raves::bag_detail
