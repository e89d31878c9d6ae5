#pragma once
// Zero-copy views between raves images and cv::Mat. Include only from .cpp files: it pulls in OpenCV.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "raves/core/image.hpp"

namespace raves {

template <typename T>
constexpr int cvDepth();
template <>
constexpr int cvDepth<std::uint8_t>() { return CV_8U; }
template <>
constexpr int cvDepth<std::uint16_t>() { return CV_16U; }
template <>
constexpr int cvDepth<float>() { return CV_32F; }

/// A cv::Mat header over the image's buffer (no copy; valid while the image lives and is not resized).
template <typename T>
cv::Mat asMat(ImageT<T>& image) {
  return cv::Mat(image.height, image.width, CV_MAKETYPE(cvDepth<T>(), image.channels), image.data.data());
}
template <typename T>
cv::Mat asMat(const ImageT<T>& image) {
  return cv::Mat(image.height, image.width, CV_MAKETYPE(cvDepth<T>(), image.channels),
                 const_cast<T*>(image.data.data()));
}

/// A copy of a cv::Mat of matching depth.
template <typename T>
ImageT<T> fromMat(const cv::Mat& mat) {
  CV_Assert(mat.depth() == cvDepth<T>());
  ImageT<T> image(mat.cols, mat.rows, mat.channels());
  cv::Mat view = asMat(image);
  mat.copyTo(view);
  return image;
}

/// One grey channel: a view of a grey image, a conversion of a BGR or BGRA one. Throws std::invalid_argument for
/// other channel counts.
inline cv::Mat greyMat(const ImageU8& image) {
  cv::Mat grey;
  switch (image.channels) {
    case 1: return asMat(image);
    case 3: cv::cvtColor(asMat(image), grey, cv::COLOR_BGR2GRAY); return grey;
    case 4: cv::cvtColor(asMat(image), grey, cv::COLOR_BGRA2GRAY); return grey;
    default:
      throw std::invalid_argument("unsupported channel count " + std::to_string(image.channels) +
                                  " (grey, BGR or BGRA expected)");
  }
}

}  // namespace raves
