#pragma once
// What every point-cloud reader shares: which file field feeds which channel, and turning per-point values
// into a PointCloud (time units, non-finite points, the read report).
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "raves/core/point_cloud.hpp"
#include "raves/io/point_cloud_io.hpp"

namespace raves::io_detail {

enum class FieldRole { None = -1, X = 0, Y, Z, Intensity, Ring, Time };
inline constexpr int kRoleCount = 6;

/// x y z; intensity|reflectivity|i|remission; ring|line|laser_id; t|time|timestamp|offset_time (any case).
FieldRole fieldRole(std::string_view name);

/// For each file field, the channel it feeds; a channel is fed by the first field that names it.
std::vector<FieldRole> assignRoles(const std::vector<std::string>& names);

/// Collects points value by value and builds the cloud.
class CloudAssembler {
 public:
  /// `roles` as from assignRoles; x, y and z must be among them (else InputError naming `source`).
  /// `integer_time`: the time field is stored as an integer, which sensors use for nanoseconds.
  CloudAssembler(std::string source, const std::vector<FieldRole>& roles, bool integer_time);

  /// Reserves for `declared` points but never more than `upper_bound` (what the bytes could hold).
  void reserve(std::size_t declared, std::size_t upper_bound);
  /// One point's values indexed by FieldRole (entries for absent channels are ignored).
  void add(const std::array<double, kRoleCount>& values);

  /// Converts time to seconds relative to the sweep, drops non-finite points and fills `report`.
  PointCloud finish(std::string format, const std::vector<std::string>& field_names, CloudReadReport* report);

 private:
  std::string source_;
  std::array<bool, kRoleCount> has_{};
  bool integer_time_;
  std::size_t non_finite_ = 0;
  std::size_t total_ = 0;
  PointCloud cloud_;
};

}  // namespace raves::io_detail
