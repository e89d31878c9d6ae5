#include "raves/bag/bag_window.hpp"

#include <cmath>

#include "raves/core/error.hpp"

namespace raves {

MessageFilter windowFilter(const BagReader& bag, const BagWindow& window) {
  if (!(window.start_s >= 0.0) || !std::isfinite(window.start_s))
    throw InputError("--start", "must be a non-negative number of seconds");
  if (window.duration_s && (!(*window.duration_s >= 0.0) || !std::isfinite(*window.duration_s)))
    throw InputError("--duration", "must be a non-negative number of seconds");
  const double length_s = double(bag.endNs() - bag.startNs()) * 1e-9;
  if (window.start_s > length_s)
    throw InputError(bag.source(), "--start " + std::to_string(window.start_s) + " s is after the recording ends (" +
                                       std::to_string(length_s) + " s long)");
  MessageFilter filter;
  filter.start_ns = bag.startNs() + std::int64_t(std::llround(window.start_s * 1e9));
  if (window.duration_s) filter.end_ns = filter.start_ns + std::int64_t(std::llround(*window.duration_s * 1e9));
  return filter;
}

}  // namespace raves
