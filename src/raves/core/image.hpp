#pragma once
// A plain owning image (row-major, interleaved channels) so that public headers need no OpenCV.
#include <cstdint>
#include <vector>

namespace raves {

template <typename T>
struct ImageT {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<T> data;

  ImageT() = default;
  ImageT(int w, int h, int c = 1, T fill = T{}) : width(w), height(h), channels(c), data(std::size_t(w) * h * c, fill) {}

  bool empty() const { return data.empty(); }
  T& at(int x, int y, int c = 0) { return data[(std::size_t(y) * width + x) * channels + c]; }
  const T& at(int x, int y, int c = 0) const { return data[(std::size_t(y) * width + x) * channels + c]; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

using ImageU8 = ImageT<std::uint8_t>;   ///< grey or BGR colour, 8 bit
using ImageU16 = ImageT<std::uint16_t>;
using ImageF = ImageT<float>;           ///< intensities, depths, scores

}  // namespace raves
