#include "raves/bag/compression.hpp"

#include <bzlib.h>
#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <memory>

#include "raves/core/error.hpp"

namespace raves::bag_detail {

namespace {

/// Runs `step(input, input_left, output, output_left, input_used, output_made)` until the stream ends, growing
/// `out` geometrically to at most one byte past `expected` (reaching that byte means the data is too long).
/// `step` returns false at the end of the compressed stream.
template <typename Step>
void drive(std::string_view in, std::uint64_t expected, std::string& out, const std::string& source, Step step) {
  const std::uint64_t cap = std::min<std::uint64_t>(expected, std::uint64_t(1) << 62) + 1;
  std::size_t produced = 0, consumed = 0;
  out.resize(std::size_t(std::min<std::uint64_t>(cap, std::max<std::uint64_t>(1 << 16, 4 * std::uint64_t(in.size())))));
  for (;;) {
    if (produced == out.size()) {
      if (out.size() >= cap) throw InputError(source, "a chunk decompresses to more than its stated size");
      out.resize(std::size_t(std::min<std::uint64_t>(cap, 2 * std::uint64_t(out.size()))));
    }
    std::size_t used = 0, made = 0;
    const bool more =
        step(in.data() + consumed, in.size() - consumed, out.data() + produced, out.size() - produced, used, made);
    consumed += used;
    produced += made;
    if (!more) break;
    if (used == 0 && made == 0) throw InputError(source, "a compressed chunk ends early");
  }
  if (produced != expected)
    throw InputError(source, "a chunk decompresses to " + std::to_string(produced) + " bytes, not the stated " +
                                 std::to_string(expected));
  out.resize(produced);
}

void bz2(std::string_view in, std::uint64_t expected, std::string& out, const std::string& source) {
  bz_stream stream{};
  if (BZ2_bzDecompressInit(&stream, 0, 0) != BZ_OK) throw InputError(source, "cannot start bz2 decompression");
  const std::unique_ptr<bz_stream, int (*)(bz_stream*)> guard(&stream, BZ2_bzDecompressEnd);
  drive(in, expected, out, source, [&](const char* src, std::size_t n, char* dst, std::size_t room, std::size_t& used, std::size_t& made) {
    stream.next_in = const_cast<char*>(src);
    stream.avail_in = unsigned(std::min<std::size_t>(n, 1u << 30));
    stream.next_out = dst;
    stream.avail_out = unsigned(std::min<std::size_t>(room, 1u << 30));
    const unsigned in_before = stream.avail_in, out_before = stream.avail_out;
    const int rc = BZ2_bzDecompress(&stream);
    used = in_before - stream.avail_in;
    made = out_before - stream.avail_out;
    if (rc != BZ_OK && rc != BZ_STREAM_END) throw InputError(source, "corrupt bz2 chunk");
    return rc == BZ_OK;
  });
}

void lz4(std::string_view in, std::uint64_t expected, std::string& out, const std::string& source) {
  LZ4F_dctx* context = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&context, LZ4F_VERSION)))
    throw InputError(source, "cannot start lz4 decompression");
  const std::unique_ptr<LZ4F_dctx, LZ4F_errorCode_t (*)(LZ4F_dctx*)> guard(context, LZ4F_freeDecompressionContext);
  drive(in, expected, out, source, [&](const char* src, std::size_t n, char* dst, std::size_t room, std::size_t& used, std::size_t& made) {
    used = n;
    made = room;
    const std::size_t hint = LZ4F_decompress(context, dst, &made, src, &used, nullptr);
    if (LZ4F_isError(hint)) throw InputError(source, std::string("corrupt lz4 chunk: ") + LZ4F_getErrorName(hint));
    return hint != 0;
  });
}

void zstd(std::string_view in, std::uint64_t expected, std::string& out, const std::string& source) {
  const std::unique_ptr<ZSTD_DStream, std::size_t (*)(ZSTD_DStream*)> stream(ZSTD_createDStream(), ZSTD_freeDStream);
  if (!stream) throw InputError(source, "cannot start zstd decompression");
  drive(in, expected, out, source, [&](const char* src, std::size_t n, char* dst, std::size_t room, std::size_t& used, std::size_t& made) {
    ZSTD_inBuffer input{src, n, 0};
    ZSTD_outBuffer output{dst, room, 0};
    const std::size_t rc = ZSTD_decompressStream(stream.get(), &output, &input);
    if (ZSTD_isError(rc)) throw InputError(source, std::string("corrupt zstd chunk: ") + ZSTD_getErrorName(rc));
    used = input.pos;
    made = output.pos;
    return rc != 0;
  });
}

}  // namespace

void decompress(Codec codec, std::string_view compressed, std::uint64_t expected_size, std::string& out,
                const std::string& source) {
  switch (codec) {
    case Codec::None:
      if (compressed.size() != expected_size) throw InputError(source, "an uncompressed chunk's size is inconsistent");
      out.assign(compressed);
      return;
    case Codec::Bz2: return bz2(compressed, expected_size, out, source);
    case Codec::Lz4: return lz4(compressed, expected_size, out, source);
    case Codec::Zstd: return zstd(compressed, expected_size, out, source);
  }
}

void decompressChunk(Codec codec, std::string& compressed, std::uint64_t expected_size, std::string& out,
                     const std::string& source) {
  if (codec == Codec::None && compressed.size() == expected_size) std::swap(compressed, out);
  else decompress(codec, compressed, expected_size, out, source);
}

std::uint64_t zstdFrameSize(std::string_view frame, const std::string& source) {
  const unsigned long long size = ZSTD_getFrameContentSize(frame.data(), frame.size());
  if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN)
    throw InputError(source, "a compressed message does not state its size");
  return size;
}

}  // namespace raves::bag_detail
