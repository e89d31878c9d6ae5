#pragma once
// The default matcher, with no learned weights: an OpenCV detector and descriptor run on both images after a
// preprocessing that makes the two modalities look alike, then mutual nearest neighbours with a ratio test.
#include <string>

#include "raves/matching/matcher.hpp"

namespace raves {

enum class FeatureDetector { Sift, Orb, Akaze };

/// What both images go through before detection. LiDAR reflectivity and visible albedo differ in level and even
/// in sign, so the raw grey values rarely match; their gradients' magnitude and locally normalised contrast do
/// more often.
enum class FeaturePreprocess {
  None,
  GradientMagnitude,  ///< Sobel magnitude after a 1 px blur, scaled by its 99th percentile
  LocalContrast,      ///< (value - local mean) / local deviation over a Gaussian window, ignoring LiDAR holes
};

struct FeatureMatcherOptions {
  /// AKAZE on gradient magnitude by measurement (accuracy_matching_route, dense simulated scans): about 9 % of its
  /// matches correct against 4 % for SIFT on gradients and 0.2 % for XFeat.
  FeatureDetector detector = FeatureDetector::Akaze;
  FeaturePreprocess preprocess = FeaturePreprocess::GradientMagnitude;
  int max_features = 4000;  ///< per image, strongest first
  float max_ratio = 0.9f;   ///< Lowe's ratio test, applied in both directions
  int hole_margin_px = 4;   ///< no keypoint this close to a LiDAR pixel without return (the border is not texture)
  double local_contrast_sigma_px = 8.0;
};

const char* featureDetectorName(FeatureDetector detector);
const char* featurePreprocessName(FeaturePreprocess preprocess);

class FeatureMatcher final : public Matcher {
 public:
  explicit FeatureMatcher(FeatureMatcherOptions options = {}) : options_(options) {}
  std::string name() const override;
  std::vector<ImageMatch> match(const ImageU8& lidar, const ImageU8& camera) const override;
  /// Finds the camera image's features once.
  std::unique_ptr<const PreparedCamera> prepare(const ImageU8& camera) const override;
  /// Each call makes its own detector, so calls may overlap.
  bool concurrent() const override { return true; }
  const FeatureMatcherOptions& options() const { return options_; }

 private:
  FeatureMatcherOptions options_;
};

}  // namespace raves
