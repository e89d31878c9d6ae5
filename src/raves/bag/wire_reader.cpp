#include "raves/bag/wire_reader.hpp"

#include "raves/core/error.hpp"

namespace raves::bag_detail {

std::uint32_t WireReader::sequenceLength(std::size_t min_element_size) {
  const std::uint32_t n = u32();
  if (min_element_size > 0 && n > (bytes_.size() - pos_) / min_element_size)
    fail("truncated: a sequence of " + std::to_string(n) + " elements does not fit in the message");
  return n;
}

std::string_view WireReader::bytes(std::size_t n) {
  if (n > bytes_.size() - pos_) fail("truncated message");
  const std::string_view out = bytes_.substr(pos_, n);
  pos_ += n;
  return out;
}

void WireReader::fail(const std::string& reason) const { throw InputError(source_, reason); }

std::unique_ptr<WireReader> makeWireReader(WireFormat wire, std::string_view data, std::string source) {
  switch (wire) {
    case WireFormat::Ros1: return makeRos1WireReader(data, std::move(source));
    case WireFormat::Cdr: return makeCdrReader(data, std::move(source));
    case WireFormat::Other: break;
  }
  throw InputError(source, "messages in this encoding cannot be decoded (ros1 or cdr expected)");
}

}  // namespace raves::bag_detail
