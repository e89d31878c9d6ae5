#include "raves/matching/feature_matcher.hpp"

#include <algorithm>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "raves/core/opencv_bridge.hpp"
#include "raves/matching/descriptor_matching.hpp"

namespace raves {
namespace {

void requireGrey(const ImageU8& image, const char* which) {
  if (!image.empty() && image.channels != 1)
    throw std::invalid_argument(std::string("FeatureMatcher: the ") + which + " image must be grey (1 channel)");
}

cv::Mat gradientMagnitude(const cv::Mat& grey) {
  cv::Mat blurred, gx, gy, magnitude;
  cv::GaussianBlur(grey, blurred, cv::Size(0, 0), 1.0);
  cv::Sobel(blurred, gx, CV_32F, 1, 0);
  cv::Sobel(blurred, gy, CV_32F, 0, 1);
  cv::magnitude(gx, gy, magnitude);
  // A percentile, not the maximum, sets the scale: a few retro-reflectors or specular spots must not darken the rest.
  std::vector<float> values(magnitude.begin<float>(), magnitude.end<float>());
  const auto p99 = values.begin() + std::ptrdiff_t(values.size() * 0.99);
  std::nth_element(values.begin(), p99, values.end());
  const double scale = *p99 > 0 ? 255.0 / *p99 : 1.0;
  cv::Mat out;
  magnitude.convertTo(out, CV_8U, scale);
  return out;
}

cv::Mat localContrast(const cv::Mat& grey, const cv::Mat& valid, double sigma) {
  cv::Mat value, weight;
  grey.convertTo(value, CV_32F);
  valid.convertTo(weight, CV_32F, 1.0 / 255.0);
  value = value.mul(weight);
  // Normalised convolution: holes in the LiDAR image neither darken nor brighten the local mean.
  cv::Mat sum_w, sum_v, sum_vv;
  cv::GaussianBlur(weight, sum_w, cv::Size(0, 0), sigma);
  cv::GaussianBlur(value, sum_v, cv::Size(0, 0), sigma);
  cv::GaussianBlur(value.mul(value).mul(weight), sum_vv, cv::Size(0, 0), sigma);
  sum_w = cv::max(sum_w, 1e-3f);
  cv::Mat mean = sum_v / sum_w;
  cv::Mat variance = sum_vv / sum_w - mean.mul(mean);
  cv::Mat deviation;
  cv::sqrt(cv::max(variance, 0.0f), deviation);
  cv::Mat z = (value - mean.mul(weight)) / (deviation + 4.0f);
  cv::Mat out;
  z.convertTo(out, CV_8U, 40.0, 128.0);
  out.setTo(0, valid == 0);
  return out;
}

cv::Ptr<cv::Feature2D> makeDetector(const FeatureMatcherOptions& options) {
  switch (options.detector) {
    case FeatureDetector::Sift: return cv::SIFT::create(options.max_features);
    case FeatureDetector::Orb: return cv::ORB::create(options.max_features);
    case FeatureDetector::Akaze: return cv::AKAZE::create();
  }
  throw std::logic_error("unknown feature detector");
}

struct Features {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
};

Features detect(const cv::Mat& grey, const cv::Mat& valid, const FeatureMatcherOptions& options) {
  cv::Mat prepared;
  switch (options.preprocess) {
    case FeaturePreprocess::None: prepared = grey; break;
    case FeaturePreprocess::GradientMagnitude: prepared = gradientMagnitude(grey); break;
    case FeaturePreprocess::LocalContrast:
      prepared = localContrast(grey, valid, options.local_contrast_sigma_px);
      break;
  }
  cv::Mat mask;
  cv::erode(valid, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                                   cv::Size(2 * options.hole_margin_px + 1, 2 * options.hole_margin_px + 1)));
  Features features;
  const auto detector = makeDetector(options);
  detector->detect(prepared, features.keypoints, mask);
  // AKAZE has no feature budget of its own: keep the strongest.
  if (int(features.keypoints.size()) > options.max_features) cv::KeyPointsFilter::retainBest(features.keypoints, options.max_features);
  if (features.keypoints.empty()) return features;
  detector->compute(prepared, features.keypoints, features.descriptors);
  return features;
}

}  // namespace

const char* featureDetectorName(FeatureDetector detector) {
  switch (detector) {
    case FeatureDetector::Sift: return "sift";
    case FeatureDetector::Orb: return "orb";
    case FeatureDetector::Akaze: return "akaze";
  }
  return "?";
}

const char* featurePreprocessName(FeaturePreprocess preprocess) {
  switch (preprocess) {
    case FeaturePreprocess::None: return "raw";
    case FeaturePreprocess::GradientMagnitude: return "gradient";
    case FeaturePreprocess::LocalContrast: return "contrast";
  }
  return "?";
}

std::shared_ptr<const Matcher> makeDefaultMatcher() { return std::make_shared<FeatureMatcher>(); }

std::string FeatureMatcher::name() const {
  return std::string(featureDetectorName(options_.detector)) + "-" + featurePreprocessName(options_.preprocess);
}

namespace {

/// The camera image's features, matched against each LiDAR rendering's.
class PreparedFeatures final : public PreparedCamera {
 public:
  PreparedFeatures(const FeatureMatcherOptions& options, Features camera)
      : options_(options), camera_(std::move(camera)) {}

  std::vector<ImageMatch> match(const ImageU8& lidar) const override {
    requireGrey(lidar, "LiDAR");
    if (lidar.empty() || camera_.descriptors.empty()) return {};
    const cv::Mat lidar_mat = asMat(lidar);
    const Features features = detect(lidar_mat, lidar_mat > 0, options_);
    if (features.descriptors.empty()) return {};
    const int norm = features.descriptors.type() == CV_8U ? cv::NORM_HAMMING : cv::NORM_L2;
    std::vector<ImageMatch> matches;
    for (const auto& pair :
         detail::mutualRatioMatches(features.descriptors, camera_.descriptors, norm, options_.max_ratio)) {
      const cv::Point2f& p = features.keypoints[pair.a].pt;
      const cv::Point2f& q = camera_.keypoints[pair.b].pt;
      matches.push_back({{p.x, p.y}, {q.x, q.y}, 1.0f - pair.ratio});
    }
    return matches;
  }

 private:
  FeatureMatcherOptions options_;
  Features camera_;
};

}  // namespace

std::unique_ptr<const PreparedCamera> FeatureMatcher::prepare(const ImageU8& camera) const {
  requireGrey(camera, "camera");
  Features features;
  if (!camera.empty()) {
    const cv::Mat camera_mat = asMat(camera);
    features = detect(camera_mat, cv::Mat(camera_mat.size(), CV_8U, cv::Scalar(255)), options_);
  }
  return std::make_unique<PreparedFeatures>(options_, std::move(features));
}

std::vector<ImageMatch> FeatureMatcher::match(const ImageU8& lidar, const ImageU8& camera) const {
  requireGrey(lidar, "LiDAR");
  requireGrey(camera, "camera");
  if (lidar.empty() || camera.empty()) return {};
  return prepare(camera)->match(lidar);
}

}  // namespace raves
