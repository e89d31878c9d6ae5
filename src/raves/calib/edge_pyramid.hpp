#pragma once
// Image edges at several resolutions, for coarse-to-fine refinement. Edges are detected anew on each
// downscaled image (not downsampled from the full-resolution ones): fine texture blurs away at coarse levels,
// so an association radius of a few coarse pixels spans degrees without landing on texture.
#include <memory>
#include <vector>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/features/edge_index.hpp"
#include "raves/features/image_edges.hpp"

namespace raves {

struct EdgeLevel {
  double scale = 1.0;                   ///< of the full-resolution image
  std::unique_ptr<CameraModel> camera;  ///< the camera at this scale
  ImageEdges edges;
  EdgeIndex index;
};

class EdgePyramid {
 public:
  /// Halves the image until it would be narrower than `min_width` px; level 0 is the full resolution.
  EdgePyramid(const ImageU8& image, const CameraModel& camera, int min_width = 120);

  int levels() const { return int(levels_.size()); }
  const EdgeLevel& level(int i) const { return levels_[i]; }
  const EdgeLevel& finest() const { return levels_.front(); }

 private:
  std::vector<EdgeLevel> levels_;
};

}  // namespace raves
