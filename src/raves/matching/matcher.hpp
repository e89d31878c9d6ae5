#pragma once
// The seam between the matching route and whatever finds 2D-2D matches between a LiDAR intensity rendering and a
// camera image, so that hand-made detectors and learned matchers are interchangeable.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "raves/core/image.hpp"

namespace raves {

/// One match: a pixel of the LiDAR rendering and a pixel of the camera image (OpenCV convention: the centre of
/// pixel (x, y) is at (x, y)), with a score in [0, 1], higher is better.
struct ImageMatch {
  Eigen::Vector2f lidar_pixel = Eigen::Vector2f::Zero();
  Eigen::Vector2f camera_pixel = Eigen::Vector2f::Zero();
  float score = 0.0f;
};

class Matcher {
 public:
  virtual ~Matcher() = default;
  /// A short name for tables and logs, e.g. "sift-gradient".
  virtual std::string name() const = 0;
  /// Matches between two 8-bit grey images. In `lidar`, value 0 means "no return" and carries no features.
  /// Empty or featureless images give no matches; images of another channel count throw std::invalid_argument.
  virtual std::vector<ImageMatch> match(const ImageU8& lidar, const ImageU8& camera) const = 0;
};

/// The matcher that needs no learned weights, chosen by measurement (see FeatureMatcherOptions).
std::shared_ptr<const Matcher> makeDefaultMatcher();

}  // namespace raves
