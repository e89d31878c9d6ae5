#pragma once
// Little-endian binary scalars as PCD (TYPE/SIZE) and PLY (property types) describe them.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

namespace raves::io_detail {

struct ScalarType {
  enum Kind { Float, Unsigned, Signed } kind = Float;
  int size = 4;  ///< bytes: 1, 2, 4 or 8

  bool isInteger() const { return kind != Float; }
  /// The value at `p` (unaligned access is fine; the host is little-endian like the files).
  double decode(const char* p) const {
    switch (kind) {
      case Float: return size == 4 ? double(load<float>(p)) : load<double>(p);
      case Unsigned:
        return size == 1 ? double(load<std::uint8_t>(p)) : size == 2 ? double(load<std::uint16_t>(p))
             : size == 4 ? double(load<std::uint32_t>(p)) : double(load<std::uint64_t>(p));
      case Signed:
        return size == 1 ? double(load<std::int8_t>(p)) : size == 2 ? double(load<std::int16_t>(p))
             : size == 4 ? double(load<std::int32_t>(p)) : double(load<std::int64_t>(p));
    }
    return 0.0;
  }
  /// Stores `v` at `p` in this type (integers are truncated; the writers pass in-range values).
  void encode(double v, char* p) const {
    switch (kind) {
      case Float: return size == 4 ? store(float(v), p) : store(v, p);
      case Unsigned:
        return size == 1 ? store(std::uint8_t(v), p) : size == 2 ? store(std::uint16_t(v), p)
             : size == 4 ? store(std::uint32_t(v), p) : store(std::uint64_t(v), p);
      case Signed:
        return size == 1 ? store(std::int8_t(v), p) : size == 2 ? store(std::int16_t(v), p)
             : size == 4 ? store(std::int32_t(v), p) : store(std::int64_t(v), p);
    }
  }

 private:
  template <typename T>
  static void store(T v, char* p) { std::memcpy(p, &v, sizeof v); }
  template <typename T>
  static T load(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
};

/// PCD's TYPE letter (F, U, I) with SIZE; nothing for combinations PCD does not define (F1, U3, ...).
std::optional<ScalarType> pcdScalarType(char type, unsigned long long size);
/// PLY's type names (char, uchar, short, ushort, int, uint, float, double and the int8 ... float64 aliases).
std::optional<ScalarType> plyScalarType(std::string_view name);

}  // namespace raves::io_detail
