// ROS 1 serialisation: little-endian, no padding; strings and variable arrays carry a u32 length;
// time is u32 seconds + u32 nanoseconds.
#include "raves/bag/wire_reader.hpp"

namespace raves::bag_detail {

namespace {

class Ros1WireReader final : public WireReader {
 public:
  Ros1WireReader(std::string_view data, std::string source) : WireReader(data, std::move(source)) {}

  std::string_view string() override { return bytes(u32()); }

  std::int64_t header(std::string* frame_id) override {
    u32();  // seq
    const std::uint32_t sec = u32(), nsec = u32();
    const std::string_view frame = string();
    if (frame_id) *frame_id = frame;
    return std::int64_t(sec) * 1000000000 + nsec;
  }

 private:
  void align(std::size_t) override {}
  bool swapBytes() const override { return false; }
};

}  // namespace

std::unique_ptr<WireReader> makeRos1WireReader(std::string_view data, std::string source) {
  return std::make_unique<Ros1WireReader>(data, std::move(source));
}

}  // namespace raves::bag_detail
