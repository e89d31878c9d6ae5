#include "raves/eval/image_corners.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"

namespace raves {

std::optional<std::vector<Eigen::Vector2d>> detectCheckerboardCorners(const ImageU8& image, int cols, int rows) {
  const cv::Mat grey = greyMat(image);
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCornersSB(grey, cv::Size(cols, rows), corners,
                                   cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY | cv::CALIB_CB_NORMALIZE_IMAGE))
    return std::nullopt;
  std::vector<Eigen::Vector2d> out;
  out.reserve(corners.size());
  for (const auto& c : corners) out.emplace_back(c.x, c.y);
  return out;
}

}  // namespace raves
