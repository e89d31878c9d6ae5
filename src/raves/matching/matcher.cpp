#include "raves/matching/matcher.hpp"

namespace raves {
namespace {

/// The default preparation: nothing found ahead, each rendering matched with the kept image.
class KeptCamera final : public PreparedCamera {
 public:
  KeptCamera(const Matcher& matcher, ImageU8 camera) : matcher_(matcher), camera_(std::move(camera)) {}
  std::vector<ImageMatch> match(const ImageU8& lidar) const override { return matcher_.match(lidar, camera_); }

 private:
  const Matcher& matcher_;
  ImageU8 camera_;
};

}  // namespace

std::unique_ptr<const PreparedCamera> Matcher::prepare(const ImageU8& camera) const {
  return std::make_unique<KeptCamera>(*this, camera);
}

}  // namespace raves
