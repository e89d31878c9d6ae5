#include "raves/matching/descriptor_matching.hpp"

#include <opencv2/features2d.hpp>

namespace raves::detail {
namespace {

struct Nearest {
  int index = -1;
  float ratio = 1.0f;
};

std::vector<Nearest> nearestWithRatio(const cv::Mat& query, const cv::Mat& train, int norm_type) {
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(norm_type).knnMatch(query, train, knn, 2);
  std::vector<Nearest> nearest(query.rows);
  for (const auto& candidates : knn) {
    if (candidates.empty()) continue;
    const cv::DMatch& best = candidates[0];
    float ratio = 0.0f;
    if (candidates.size() > 1)
      ratio = candidates[1].distance > 0 ? best.distance / candidates[1].distance : 1.0f;
    nearest[best.queryIdx] = {best.trainIdx, ratio};
  }
  return nearest;
}

}  // namespace

std::vector<DescriptorPair> mutualRatioMatches(const cv::Mat& a, const cv::Mat& b, int norm_type, float max_ratio) {
  if (a.empty() || b.empty()) return {};
  const auto forward = nearestWithRatio(a, b, norm_type);
  const auto backward = nearestWithRatio(b, a, norm_type);
  std::vector<DescriptorPair> pairs;
  for (int i = 0; i < a.rows; ++i) {
    const int j = forward[i].index;
    if (j < 0 || backward[j].index != i) continue;
    const float ratio = std::max(forward[i].ratio, backward[j].ratio);
    if (ratio <= max_ratio) pairs.push_back({i, j, ratio});
  }
  return pairs;
}

}  // namespace raves::detail
