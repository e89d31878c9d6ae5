#pragma once
// Mutual nearest neighbours with Lowe's ratio test, shared by the matchers. Include only from .cpp files: it
// pulls in OpenCV.
#include <opencv2/core.hpp>
#include <vector>

namespace raves::detail {

struct DescriptorPair {
  int a = 0, b = 0;    ///< rows of the two descriptor matrices
  float ratio = 0.0f;  ///< nearest over second-nearest distance, the worse of the two directions (0: unique)
};

/// Pairs of rows that are each other's nearest neighbour under `norm_type` and whose nearest neighbour beats the
/// second by `max_ratio` in both directions.
std::vector<DescriptorPair> mutualRatioMatches(const cv::Mat& a, const cv::Mat& b, int norm_type, float max_ratio);

}  // namespace raves::detail
