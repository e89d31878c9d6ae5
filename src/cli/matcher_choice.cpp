#include "matcher_choice.hpp"

#include "raves/core/error.hpp"
#include "raves/matching/feature_matcher.hpp"
#include "raves/matching/xfeat_matcher.hpp"

namespace raves::cli {

std::shared_ptr<const Matcher> matcherByName(const std::string& name, const std::string& xfeat_model) {
  if (name == "none") return nullptr;
  if (name == "xfeat") {
    if (xfeat_model.empty()) throw InputError("--matcher", "xfeat needs --xfeat-model (the network's .onnx file)");
    return std::make_shared<XFeatMatcher>(xfeat_model);
  }
  FeatureMatcherOptions options;  // each detector on gradient-magnitude images, the default preprocessing
  if (name == "akaze") options.detector = FeatureDetector::Akaze;
  else if (name == "sift") options.detector = FeatureDetector::Sift;
  else if (name == "orb") options.detector = FeatureDetector::Orb;
  else throw InputError("--matcher", "unknown matcher '" + name + "': use " + kMatcherNames);
  return std::make_shared<FeatureMatcher>(options);
}

}  // namespace raves::cli
