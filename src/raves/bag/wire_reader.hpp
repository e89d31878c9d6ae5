#pragma once
// Field-by-field reading of a serialised ROS message, the same calls for both wire formats: ROS 1 (packed
// little-endian) and CDR (aligned, either byte order). Every read is bounds-checked; a short message is an
// InputError naming the source (internal to the bag module).
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "raves/bag/bag_reader.hpp"

namespace raves::bag_detail {

class WireReader {
 public:
  virtual ~WireReader() = default;

  std::uint8_t u8() { return value<std::uint8_t>(); }
  std::uint32_t u32() { return value<std::uint32_t>(); }
  std::int32_t i32() { return value<std::int32_t>(); }
  std::uint64_t u64() { return value<std::uint64_t>(); }
  float f32() { return value<float>(); }
  double f64() { return value<double>(); }
  bool boolean() { return u8() != 0; }
  /// The next string (without CDR's terminating NUL).
  virtual std::string_view string() = 0;
  /// A sequence's element count (u32 in both formats); checked against the bytes left at `min_element_size` each.
  std::uint32_t sequenceLength(std::size_t min_element_size);
  /// `n` raw bytes (the body of a uint8[] field).
  std::string_view bytes(std::size_t n);
  /// std_msgs/Header: stamp in nanoseconds and frame id (ROS 1 has a sequence number first).
  virtual std::int64_t header(std::string* frame_id) = 0;

  const std::string& source() const { return source_; }
  [[noreturn]] void fail(const std::string& reason) const;

 protected:
  WireReader(std::string_view bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}
  /// Moves to the next multiple of `size` (CDR alignment); ROS 1 does nothing.
  virtual void align(std::size_t size) = 0;
  virtual bool swapBytes() const = 0;

  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::string source_;

 private:
  template <typename T>
  T value() {
    align(sizeof(T));
    const std::string_view raw = bytes(sizeof(T));
    unsigned char buffer[sizeof(T)];
    std::memcpy(buffer, raw.data(), sizeof(T));
    if (swapBytes())
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(buffer[i], buffer[sizeof(T) - 1 - i]);
    T v;
    std::memcpy(&v, buffer, sizeof(T));
    return v;
  }
};

/// A reader for one message of the given wire format (CDR: its encapsulation header is checked and skipped).
/// `source` names the recording and topic in errors.
std::unique_ptr<WireReader> makeWireReader(WireFormat wire, std::string_view data, std::string source);
std::unique_ptr<WireReader> makeRos1WireReader(std::string_view data, std::string source);
std::unique_ptr<WireReader> makeCdrReader(std::string_view data, std::string source);

}  // namespace raves::bag_detail
