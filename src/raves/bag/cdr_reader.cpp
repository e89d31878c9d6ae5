// CDR as ROS 2 writes it: a 4-byte encapsulation header (representation id, options), then fields aligned to
// their size relative to the end of that header (XCDR1: up to 8; XCDR2: up to 4). Strings carry a u32 length
// that counts their terminating NUL; builtin_interfaces/Time is i32 seconds + u32 nanoseconds.
#include "raves/bag/wire_reader.hpp"

namespace raves::bag_detail {

namespace {

class CdrReader final : public WireReader {
 public:
  CdrReader(std::string_view data, std::string source) : WireReader(data, std::move(source)) {
    const std::string_view head = bytes(4);
    const int representation = (std::uint8_t(head[0]) << 8) | std::uint8_t(head[1]);
    switch (representation) {
      case 0x0000: big_endian_ = true; break;                   // CDR_BE
      case 0x0001: break;                                       // CDR_LE
      case 0x0006: big_endian_ = true; max_align_ = 4; break;   // CDR2_BE
      case 0x0007: max_align_ = 4; break;                       // CDR2_LE
      default: fail("unsupported CDR representation 0x" + hex(representation) + " (plain CDR or CDR2 expected)");
    }
    origin_ = pos_;
  }

  std::string_view string() override {
    const std::uint32_t n = u32();
    if (n == 0) return {};  // some writers emit an empty string as length 0
    const std::string_view s = bytes(n);
    if (s.back() != '\0') fail("a CDR string lacks its terminating NUL");
    return s.substr(0, n - 1);
  }

  std::int64_t header(std::string* frame_id) override {
    const std::int32_t sec = i32();
    const std::uint32_t nsec = u32();
    const std::string_view frame = string();
    if (frame_id) *frame_id = frame;
    return std::int64_t(sec) * 1000000000 + nsec;
  }

 private:
  static std::string hex(int v) {
    static const char* digits = "0123456789abcdef";
    return {digits[(v >> 12) & 15], digits[(v >> 8) & 15], digits[(v >> 4) & 15], digits[v & 15]};
  }
  void align(std::size_t size) override {
    const std::size_t a = std::min(size, max_align_);
    const std::size_t misalign = (pos_ - origin_) % a;
    if (misalign) bytes(a - misalign);
  }
  bool swapBytes() const override { return big_endian_; }

  bool big_endian_ = false;
  std::size_t max_align_ = 8;
  std::size_t origin_ = 0;
};

}  // namespace

std::unique_ptr<WireReader> makeCdrReader(std::string_view data, std::string source) {
  return std::make_unique<CdrReader>(data, std::move(source));
}

}  // namespace raves::bag_detail
