#pragma once
// Little-endian values from a byte range, every read bounds-checked: a short range is an InputError naming the
// source and what was being read (internal to the bag module).
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "raves/core/error.hpp"

namespace raves::bag_detail {

class ByteCursor {
 public:
  ByteCursor(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(&source) {}
  /// The cursor only views its bytes: a temporary string would be gone before the first read.
  ByteCursor(std::string&& bytes, const std::string& source) = delete;

  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool atEnd() const { return pos_ == bytes_.size(); }
  const std::string& source() const { return *source_; }

  template <typename T>
  T get(const char* what) {
    T v;
    std::memcpy(&v, take(sizeof v, what).data(), sizeof v);
    return v;
  }
  std::uint8_t u8(const char* what) { return get<std::uint8_t>(what); }
  std::uint16_t u16(const char* what) { return get<std::uint16_t>(what); }
  std::uint32_t u32(const char* what) { return get<std::uint32_t>(what); }
  std::uint64_t u64(const char* what) { return get<std::uint64_t>(what); }
  /// The next `n` bytes.
  std::string_view take(std::uint64_t n, const char* what) {
    if (n > remaining()) fail(std::string("truncated ") + what);
    const std::string_view out = bytes_.substr(pos_, n);
    pos_ += n;
    return out;
  }
  void skip(std::uint64_t n, const char* what) { take(n, what); }
  /// A u32 length followed by that many bytes (ROS 1 strings, MCAP strings and byte arrays).
  std::string_view lengthPrefixed(const char* what) { return take(u32(what), what); }

  [[noreturn]] void fail(const std::string& reason) const { throw InputError(*source_, reason); }

 private:
  std::string_view bytes_;
  const std::string* source_;
  std::size_t pos_ = 0;
};

}  // namespace raves::bag_detail
