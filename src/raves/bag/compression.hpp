#pragma once
// Chunk decompression for the recording formats: bz2 (ROS 1), lz4 frames (ROS 1, MCAP), zstd (MCAP, ROS 2).
#include <cstdint>
#include <string>
#include <string_view>

namespace raves::bag_detail {

enum class Codec { None, Bz2, Lz4, Zstd };

/// Decompresses `compressed` into `out` (its storage is reused), which must come to exactly `expected_size`
/// bytes. The buffer grows with the output actually produced, so a corrupt size cannot claim memory the data
/// does not fill. Throws InputError naming `source` on corrupt data or a size mismatch.
void decompress(Codec codec, std::string_view compressed, std::uint64_t expected_size, std::string& out,
                const std::string& source);

/// As decompress, for a chunk read into `compressed`: an uncompressed chunk is swapped into `out`, not copied
/// (`compressed` then holds `out`'s old storage, for the next read).
void decompressChunk(Codec codec, std::string& compressed, std::uint64_t expected_size, std::string& out,
                     const std::string& source);

/// The decompressed size a zstd frame states (ROS 2 compresses each message as one frame); InputError when unstated.
std::uint64_t zstdFrameSize(std::string_view frame, const std::string& source);

}  // namespace raves::bag_detail
