#pragma once
// A stretch of a recording given as the command line gives it: seconds after the first message, for a duration.
#include <optional>

#include "raves/bag/bag_reader.hpp"

namespace raves {

struct BagWindow {
  double start_s = 0.0;                 ///< seconds after the recording's first message
  std::optional<double> duration_s;     ///< nothing: to the end
};

/// The filter for the window's recording times (topics left empty). Throws InputError naming the recording
/// when the start or duration is negative or the window starts after the recording ends.
MessageFilter windowFilter(const BagReader& bag, const BagWindow& window);

}  // namespace raves
