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

/// A camera image as a matcher has described it, to be matched against several LiDAR renderings (the matching
/// route renders a spinning LiDAR's cloud through six views) without describing the photo again for each.
class PreparedCamera {
 public:
  virtual ~PreparedCamera() = default;
  /// The same matches as Matcher::match(lidar, camera) with the prepared camera image.
  virtual std::vector<ImageMatch> match(const ImageU8& lidar) const = 0;
};

class Matcher {
 public:
  virtual ~Matcher() = default;
  /// A short name for tables and logs, e.g. "sift-gradient".
  virtual std::string name() const = 0;
  /// Matches between two 8-bit grey images. In `lidar`, value 0 means "no return" and carries no features.
  /// Empty or featureless images give no matches; images of another channel count throw std::invalid_argument.
  virtual std::vector<ImageMatch> match(const ImageU8& lidar, const ImageU8& camera) const = 0;
  /// `camera` made ready for matching. By default a copy of it, matched pair by pair; matchers that describe each
  /// image on its own describe it once here. The matcher must outlive what it returns.
  virtual std::unique_ptr<const PreparedCamera> prepare(const ImageU8& camera) const;
  /// Whether match() and what prepare() returns may run on several threads at once (then the matching route
  /// matches its views side by side). By default not: a network may keep its buffers between calls.
  virtual bool concurrent() const { return false; }
};

/// The matcher that needs no learned weights, chosen by measurement (see FeatureMatcherOptions).
std::shared_ptr<const Matcher> makeDefaultMatcher();

}  // namespace raves
