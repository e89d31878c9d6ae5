#pragma once
// The feature-contribution heat map (the paper's Fig. 4): every refinement feature drawn where it projects,
// coloured by its total contribution, over a dimmed copy of the image.
#include <Eigen/Core>
#include <vector>

#include "raves/core/image.hpp"

namespace raves {

/// Colours run from yellow (low contribution) to green (high), as in the paper; the scale spans the 2nd to
/// 98th percentile of the contributions so that one outlier does not wash out the rest.
ImageU8 contributionHeatMap(const ImageU8& image, const std::vector<Eigen::Vector2d>& pixels,
                            const std::vector<double>& contributions);

}  // namespace raves
