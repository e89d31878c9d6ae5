#include "raves/render/undistort.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "raves/core/opencv_bridge.hpp"

namespace raves {

PinholeCamera undistortedCamera(const CameraModel& source, int width, int height, double focal) {
  const int w = width > 0 ? width : source.width(), h = height > 0 ? height : source.height();
  Eigen::Matrix3d K;
  if (const auto* pinhole = dynamic_cast<const PinholeCamera*>(&source)) K = pinhole->K();
  else if (const auto* fisheye = dynamic_cast<const FisheyeCamera*>(&source)) K = fisheye->K();
  else if (focal > 0) K << focal, 0, 0.5 * (source.width() - 1), 0, focal, 0.5 * (source.height() - 1), 0, 0, 1;
  else throw std::invalid_argument("undistortedCamera: a " + source.name() + " camera needs a focal length given");
  const double fx = focal > 0 ? focal : K(0, 0), fy = fx * K(1, 1) / K(0, 0);
  return PinholeCamera(w, h, fx, fy, K(0, 2) + 0.5 * (w - source.width()), K(1, 2) + 0.5 * (h - source.height()));
}

UndistortedImage undistortImage(const ImageU8& image, const CameraModel& source, const PinholeCamera& target) {
  if (image.width != source.width() || image.height != source.height())
    throw std::invalid_argument("undistortImage: the image is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " but the camera is " + std::to_string(source.width()) +
                                "x" + std::to_string(source.height()));
  const int w = target.width(), h = target.height();
  cv::Mat map_x(h, w, CV_32F), map_y(h, w, CV_32F);
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        std::optional<Eigen::Vector2d> px;
        if (const auto bearing = target.unproject({double(x), double(y)})) px = source.project(*bearing);
        // -1 lies outside the source, so remap's constant border paints it black.
        map_x.at<float>(y, x) = px ? float(px->x()) : -1.0f;
        map_y.at<float>(y, x) = px ? float(px->y()) : -1.0f;
      }
  });
  UndistortedImage out{ImageU8(w, h, image.channels), target};
  cv::Mat destination = asMat(out.image);
  cv::remap(asMat(image), destination, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

}  // namespace raves
