#pragma once
// Inner checkerboard corners in an image.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "raves/core/image.hpp"

namespace raves {

/// cols x rows inner corners, sub-pixel (OpenCV findChessboardCornersSB, accuracy mode), row by row with cols
/// per row, in the image's own (distorted) pixels; nothing when the board is not found.
std::optional<std::vector<Eigen::Vector2d>> detectCheckerboardCorners(const ImageU8& image, int cols, int rows);

}  // namespace raves
