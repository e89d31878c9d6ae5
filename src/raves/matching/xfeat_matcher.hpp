#pragma once
// An optional learned backend: the XFeat network (ONNX, run by OpenCV's dnn module) for keypoints and
// descriptors on both images, matched by mutual nearest neighbours. The model file is the user's; nothing of it
// is built in.
#include <memory>
#include <string>

#include "raves/matching/matcher.hpp"

namespace raves {

struct XFeatOptions {
  int max_keypoints = 2000;        ///< per image, by heat times reliability
  float detection_threshold = 0.05f;  ///< on the keypoint heat map, after 5x5 non-maximum suppression
  float max_ratio = 1.0f;          ///< 1: mutual nearest neighbours only, as XFeat's authors match
  int hole_margin_px = 4;          ///< no keypoint this close to a LiDAR pixel without return
};

class XFeatMatcher final : public Matcher {
 public:
  /// Loads the network; throws InputError naming `model_path` when it cannot be read or is not XFeat's layout.
  explicit XFeatMatcher(const std::string& model_path, XFeatOptions options = {});
  ~XFeatMatcher() override;
  std::string name() const override { return "xfeat"; }
  /// Not safe to call from several threads at once on one matcher (the network keeps its buffers).
  std::vector<ImageMatch> match(const ImageU8& lidar, const ImageU8& camera) const override;
  /// Runs the network on the camera image once; the same thread rule holds for what it returns.
  std::unique_ptr<const PreparedCamera> prepare(const ImageU8& camera) const override;

 private:
  struct Network;
  std::unique_ptr<Network> network_;
  XFeatOptions options_;
};

}  // namespace raves
