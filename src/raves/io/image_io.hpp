#pragma once
// Images through OpenCV's codecs: 8- and 16-bit, grey and colour. 16-bit images are scaled to 8 bit
// (by their 99.9th percentile) since every later stage works on 8-bit data.
#include <filesystem>
#include <string>
#include <string_view>

#include "raves/core/image.hpp"

namespace raves {

/// Grey images come back with 1 channel, colour with 3 (BGR); alpha is dropped. Throws InputError.
ImageU8 readImage(const std::filesystem::path& path);
/// An encoded image (PNG, JPEG, ... in memory) as readImage would return it; `source` names it in errors.
ImageU8 decodeImage(const std::string& source, std::string_view encoded);
/// 16-bit to 8-bit the way readImage scales 16-bit files.
ImageU8 to8Bit(const ImageU16& image);
/// PNG or JPEG by extension; creates no directories. Throws InputError when the file cannot be written.
void writeImage(const std::filesystem::path& path, const ImageU8& image);

}  // namespace raves
