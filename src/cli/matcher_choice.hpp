#pragma once
// The matching route's matcher as the command line names it.
#include <memory>
#include <string>

#include "raves/matching/matcher.hpp"

namespace raves::cli {

/// The names `--matcher` takes, for the help text.
inline constexpr const char* kMatcherNames = "akaze (default), sift, orb, xfeat (with --xfeat-model) or none";

/// "none" gives null (the matcher-free route alone); an unknown name or xfeat without a model is an InputError.
std::shared_ptr<const Matcher> matcherByName(const std::string& name, const std::string& xfeat_model);

}  // namespace raves::cli
