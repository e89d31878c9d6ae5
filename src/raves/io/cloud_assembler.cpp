#include "raves/io/cloud_assembler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "raves/core/error.hpp"
#include "raves/io/text_tokens.hpp"

namespace raves::io_detail {

FieldRole fieldRole(std::string_view name) {
  const std::string n = toLower(name);
  if (n == "x") return FieldRole::X;
  if (n == "y") return FieldRole::Y;
  if (n == "z") return FieldRole::Z;
  if (n == "intensity" || n == "reflectivity" || n == "i" || n == "remission") return FieldRole::Intensity;
  if (n == "ring" || n == "line" || n == "laser_id") return FieldRole::Ring;
  if (n == "t" || n == "time" || n == "timestamp" || n == "offset_time") return FieldRole::Time;
  return FieldRole::None;
}

std::vector<FieldRole> assignRoles(const std::vector<std::string>& names) {
  std::vector<FieldRole> roles;
  std::array<bool, kRoleCount> taken{};
  for (const auto& name : names) {
    FieldRole role = fieldRole(name);
    if (role != FieldRole::None) {
      if (taken[int(role)]) role = FieldRole::None;  // e.g. Ouster's reflectivity after intensity
      else taken[int(role)] = true;
    }
    roles.push_back(role);
  }
  return roles;
}

CloudAssembler::CloudAssembler(std::string source, const std::vector<FieldRole>& roles, bool integer_time)
    : source_(std::move(source)), integer_time_(integer_time) {
  for (FieldRole r : roles)
    if (r != FieldRole::None) has_[int(r)] = true;
  if (!has_[int(FieldRole::X)] || !has_[int(FieldRole::Y)] || !has_[int(FieldRole::Z)])
    throw InputError(source_, "the cloud has no x, y and z fields");
}

void CloudAssembler::reserve(std::size_t declared, std::size_t upper_bound) {
  const std::size_t n = std::min(declared, upper_bound);
  cloud_.points.reserve(n);
  if (has_[int(FieldRole::Intensity)]) cloud_.intensity.reserve(n);
  if (has_[int(FieldRole::Ring)]) cloud_.ring.reserve(n);
  if (has_[int(FieldRole::Time)]) cloud_.time.reserve(n);
}

void CloudAssembler::add(const std::array<double, kRoleCount>& v) {
  ++total_;
  bool finite = std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
  for (int r = int(FieldRole::Intensity); r < kRoleCount; ++r) finite = finite && (!has_[r] || std::isfinite(v[r]));
  // float64 coordinates beyond float's range would become infinite in the cloud.
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  finite = finite && std::abs(v[0]) <= kFloatMax && std::abs(v[1]) <= kFloatMax && std::abs(v[2]) <= kFloatMax;
  if (has_[int(FieldRole::Intensity)]) finite = finite && std::abs(v[int(FieldRole::Intensity)]) <= kFloatMax;
  if (!finite) {
    ++non_finite_;
    return;
  }
  cloud_.points.emplace_back(float(v[0]), float(v[1]), float(v[2]));
  if (has_[int(FieldRole::Intensity)]) cloud_.intensity.push_back(float(v[int(FieldRole::Intensity)]));
  if (has_[int(FieldRole::Ring)]) {
    const double ring = std::clamp(v[int(FieldRole::Ring)], 0.0, 65535.0);
    cloud_.ring.push_back(static_cast<std::uint16_t>(ring));
  }
  if (has_[int(FieldRole::Time)]) cloud_.time.push_back(v[int(FieldRole::Time)]);
}

PointCloud CloudAssembler::finish(std::string format, const std::vector<std::string>& field_names,
                                  CloudReadReport* report) {
  auto& t = cloud_.time;
  if (!t.empty()) {
    // Units: integer time fields (Livox offset_time, Ouster t) are nanoseconds; so are floating values too
    // large to be seconds (absolute Unix nanoseconds are ~1.7e18). Everything else is taken as seconds.
    const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
    const double largest = std::max(std::abs(*lo), std::abs(*hi));
    if (integer_time_ || largest > 1e12)
      for (double& x : t) x *= 1e-9;
    // Absolute stamps (later than ~11 days after the epoch) are made relative to the sweep's first point.
    const double first = *std::min_element(t.begin(), t.end());
    if (first > 1e6)
      for (double& x : t) x -= first;
  }
  if (report) {
    report->points_in_file = total_;
    report->dropped_non_finite = non_finite_;
    report->fields = field_names;
    report->format = std::move(format);
  }
  return std::move(cloud_);
}

}  // namespace raves::io_detail
