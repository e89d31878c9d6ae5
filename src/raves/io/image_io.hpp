#pragma once
// Images through OpenCV's codecs: 8- and 16-bit, grey and colour. 16-bit images are scaled to 8 bit
// (by their 99.9th percentile) since every later stage works on 8-bit data.
#include <filesystem>

#include "raves/core/image.hpp"

namespace raves {

/// Grey images come back with 1 channel, colour with 3 (BGR); alpha is dropped. Throws InputError.
ImageU8 readImage(const std::filesystem::path& path);
/// PNG or JPEG by extension; creates no directories. Throws InputError when the file cannot be written.
void writeImage(const std::filesystem::path& path, const ImageU8& image);

}  // namespace raves
