#include "raves/matching/xfeat_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>
#include <limits>
#include <stdexcept>

#include "raves/core/error.hpp"
#include "raves/core/opencv_bridge.hpp"
#include "raves/matching/descriptor_matching.hpp"

namespace raves {
namespace {

constexpr int kInput = 640;   // the exported network's fixed input size
constexpr int kCell = 8;      // output stride
constexpr int kGrid = kInput / kCell;

struct Outputs {
  cv::Mat descriptors;  ///< 64 x (80*80)
  cv::Mat logits;       ///< 65 x (80*80)
  cv::Mat reliability;  ///< 80 x 80
};

/// Picks the three outputs by their channel counts, which is all their layout promises.
Outputs splitOutputs(const std::vector<cv::Mat>& blobs) {
  Outputs out;
  for (const cv::Mat& blob : blobs) {
    if (blob.dims != 4 || blob.size[2] != kGrid || blob.size[3] != kGrid) continue;
    const cv::Mat planes(blob.size[1], kGrid * kGrid, CV_32F, const_cast<float*>(blob.ptr<float>()));
    if (blob.size[1] == 64) out.descriptors = planes.clone();
    else if (blob.size[1] == 65) out.logits = planes.clone();
    else if (blob.size[1] == 1) out.reliability = planes.reshape(1, kGrid).clone();
  }
  return out;
}

/// Full-resolution keypoint heat map: softmax over the 65 channels of each cell, the 64 pixel channels laid out
/// row-major in the 8x8 cell, the "no keypoint" channel dropped.
cv::Mat heatMap(const cv::Mat& logits) {
  cv::Mat heat(kInput, kInput, CV_32F);
  for (int cell = 0; cell < kGrid * kGrid; ++cell) {
    float top = -std::numeric_limits<float>::infinity();
    for (int c = 0; c < 65; ++c) top = std::max(top, logits.at<float>(c, cell));
    float sum = 0.0f;
    for (int c = 0; c < 65; ++c) sum += std::exp(logits.at<float>(c, cell) - top);
    const int cy = cell / kGrid, cx = cell % kGrid;
    for (int c = 0; c < 64; ++c)
      heat.at<float>(cy * kCell + c / kCell, cx * kCell + c % kCell) = std::exp(logits.at<float>(c, cell) - top) / sum;
  }
  return heat;
}

/// Bilinear sample of one 80 x 80 plane at grid coordinates (x, y), clamped to the grid.
float bilinear(const float* base, float x, float y) {
  x = std::clamp(x, 0.0f, float(kGrid - 1));
  y = std::clamp(y, 0.0f, float(kGrid - 1));
  const int x0 = std::min(int(x), kGrid - 2), y0 = std::min(int(y), kGrid - 2);
  const float fx = x - x0, fy = y - y0;
  auto at = [&](int yy, int xx) { return base[yy * kGrid + xx]; };
  return (1 - fy) * ((1 - fx) * at(y0, x0) + fx * at(y0, x0 + 1)) + fy * ((1 - fx) * at(y0 + 1, x0) + fx * at(y0 + 1, x0 + 1));
}

struct Keypoints {
  std::vector<cv::Point2f> positions;  ///< in the original image
  cv::Mat descriptors;                 ///< one L2-normalised row each
};

}  // namespace

struct XFeatMatcher::Network {
  cv::dnn::Net net;
};

XFeatMatcher::XFeatMatcher(const std::string& model_path, XFeatOptions options)
    : network_(std::make_unique<Network>()), options_(options) {
  try {
    network_->net = cv::dnn::readNetFromONNX(model_path);
  } catch (const cv::Exception& e) {
    throw InputError(model_path, "cannot load the XFeat network (" + std::string(e.what()) + ")");
  }
  if (network_->net.empty()) throw InputError(model_path, "cannot load the XFeat network");
}

XFeatMatcher::~XFeatMatcher() = default;

namespace {

Keypoints detectXFeat(cv::dnn::Net& net, const ImageU8& image, const cv::Mat& valid, const XFeatOptions& options) {
  cv::Mat colour;
  cv::cvtColor(asMat(image), colour, cv::COLOR_GRAY2BGR);
  net.setInput(cv::dnn::blobFromImage(colour, 1.0 / 255.0, cv::Size(kInput, kInput)));
  std::vector<cv::Mat> blobs;
  net.forward(blobs, net.getUnconnectedOutLayersNames());
  const Outputs out = splitOutputs(blobs);
  if (out.descriptors.empty() || out.logits.empty() || out.reliability.empty())
    throw std::runtime_error("XFeatMatcher: the network's outputs are not XFeat's (64, 65 and 1 channels at 80x80)");

  const cv::Mat heat = heatMap(out.logits);
  cv::Mat dilated;
  cv::dilate(heat, dilated, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  const float sx = float(image.width) / kInput, sy = float(image.height) / kInput;
  struct Scored {
    float score;
    cv::Point2f at;  ///< in the 640 x 640 input
  };
  std::vector<Scored> scored;
  for (int y = 0; y < kInput; ++y)
    for (int x = 0; x < kInput; ++x) {
      const float h = heat.at<float>(y, x);
      if (h < options.detection_threshold || h < dilated.at<float>(y, x)) continue;
      const int ix = std::clamp(int((x + 0.5f) * sx), 0, image.width - 1), iy = std::clamp(int((y + 0.5f) * sy), 0, image.height - 1);
      if (!valid.empty() && valid.at<std::uint8_t>(iy, ix) == 0) continue;
      const float r = bilinear(out.reliability.ptr<float>(), (x + 0.5f) / kCell - 0.5f,
                               (y + 0.5f) / kCell - 0.5f);
      scored.push_back({h * r, cv::Point2f(float(x), float(y))});
    }
  const std::size_t keep = std::min<std::size_t>(scored.size(), std::size_t(std::max(0, options.max_keypoints)));
  std::partial_sort(scored.begin(), scored.begin() + std::ptrdiff_t(keep), scored.end(),
                    [](const Scored& a, const Scored& b) { return a.score > b.score; });
  Keypoints keypoints;
  keypoints.descriptors = cv::Mat(int(keep), 64, CV_32F);
  for (std::size_t k = 0; k < keep; ++k) {
    const cv::Point2f p = scored[k].at;
    float* row = keypoints.descriptors.ptr<float>(int(k));
    for (int c = 0; c < 64; ++c)
      row[c] = bilinear(out.descriptors.ptr<float>(c), (p.x + 0.5f) / kCell - 0.5f,
                        (p.y + 0.5f) / kCell - 0.5f);
    cv::Mat r(1, 64, CV_32F, row);
    cv::normalize(r, r);
    keypoints.positions.emplace_back((p.x + 0.5f) * sx - 0.5f, (p.y + 0.5f) * sy - 0.5f);
  }
  return keypoints;
}

void requireGrey(const ImageU8& image) {
  if (!image.empty() && image.channels != 1) throw std::invalid_argument("XFeatMatcher: images must be grey");
}

/// The camera image's keypoints, matched against each LiDAR rendering's.
class PreparedKeypoints final : public PreparedCamera {
 public:
  PreparedKeypoints(cv::dnn::Net& net, const XFeatOptions& options, Keypoints camera)
      : net_(net), options_(options), camera_(std::move(camera)) {}

  std::vector<ImageMatch> match(const ImageU8& lidar) const override {
    requireGrey(lidar);
    if (lidar.empty() || camera_.descriptors.empty()) return {};
    cv::Mat valid;
    const int k = 2 * options_.hole_margin_px + 1;
    cv::erode(asMat(lidar) > 0, valid, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
    const Keypoints keypoints = detectXFeat(net_, lidar, valid, options_);
    std::vector<ImageMatch> matches;
    for (const auto& pair :
         detail::mutualRatioMatches(keypoints.descriptors, camera_.descriptors, cv::NORM_L2, options_.max_ratio)) {
      const cv::Point2f& p = keypoints.positions[pair.a];
      const cv::Point2f& q = camera_.positions[pair.b];
      matches.push_back({{p.x, p.y}, {q.x, q.y}, 1.0f - pair.ratio});
    }
    return matches;
  }

 private:
  cv::dnn::Net& net_;
  XFeatOptions options_;
  Keypoints camera_;
};

}  // namespace

std::unique_ptr<const PreparedCamera> XFeatMatcher::prepare(const ImageU8& camera) const {
  requireGrey(camera);
  Keypoints keypoints;
  if (!camera.empty()) keypoints = detectXFeat(network_->net, camera, cv::Mat(), options_);
  return std::make_unique<PreparedKeypoints>(network_->net, options_, std::move(keypoints));
}

std::vector<ImageMatch> XFeatMatcher::match(const ImageU8& lidar, const ImageU8& camera) const {
  requireGrey(lidar);
  requireGrey(camera);
  if (lidar.empty() || camera.empty()) return {};
  return prepare(camera)->match(lidar);
}

}  // namespace raves
