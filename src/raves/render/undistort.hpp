#pragma once
// Image undistortion to a distortion-free pinhole, for any camera model: each target pixel is unprojected
// through the target pinhole and projected through the source model (radtan, fisheye or equirectangular alike).
#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"

namespace raves {

/// A distortion-free pinhole to undistort `source` into. width / height 0: the source's size; focal 0: the
/// source's fx (fy keeps the source's aspect). The principal point is the source's, moved by half the size change
/// so that it keeps its place relative to the image centre. An equirectangular source has no focal length, so
/// it needs `focal` and gets the image centre as principal point.
PinholeCamera undistortedCamera(const CameraModel& source, int width = 0, int height = 0, double focal = 0.0);

struct UndistortedImage {
  ImageU8 image;
  PinholeCamera camera;
};

/// Resamples `image` (taken by `source`) as `target` would see it, bilinearly; pixels the source does not see
/// are black. Throws std::invalid_argument when the image size differs from the source camera's.
UndistortedImage undistortImage(const ImageU8& image, const CameraModel& source, const PinholeCamera& target);

}  // namespace raves
