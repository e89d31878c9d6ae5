#include "raves/calib/edge_pyramid.hpp"

#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"

namespace raves {

EdgePyramid::EdgePyramid(const ImageU8& image, const CameraModel& camera, int min_width) {
  ImageEdges full = detectImageEdges(image);
  EdgeIndex full_index(full);
  levels_.push_back({1.0, camera.clone(), std::move(full), std::move(full_index)});
  cv::Mat current = asMat(image).clone();
  while (current.cols / 2 >= min_width) {
    cv::Mat half;
    cv::pyrDown(current, half);
    current = half;
    ImageEdgeOptions options;
    options.min_chain_pixels = 8;  // chains shrink with the image
    ImageEdges edges = detectImageEdges(fromMat<std::uint8_t>(current), options);
    EdgeIndex index(edges);
    const double scale = double(current.cols) / image.width;
    levels_.push_back({scale, camera.scaled(scale), std::move(edges), std::move(index)});
  }
}

}  // namespace raves
