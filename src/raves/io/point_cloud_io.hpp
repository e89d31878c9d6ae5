#pragma once
// Point cloud files: PCD v0.7 (ascii, binary, binary_compressed; any field layout), PLY (ascii, binary
// little-endian), KITTI .bin (float32 x y z intensity) and raw float32 .bin with a given field list.
// Every reader throws raves::InputError naming the file and the reason; none crashes on bad bytes.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "raves/core/point_cloud.hpp"

namespace raves {

struct CloudReadOptions {
  /// Field names of a raw float32 .bin, in file order: x, y, z, intensity, ring, time; "_" skips a float.
  /// Empty: KITTI's x, y, z, intensity, or for files named *.pcd.bin nuScenes' x, y, z, intensity, ring.
  std::vector<std::string> bin_fields;
};

struct CloudReadReport {
  std::size_t points_in_file = 0;
  std::size_t dropped_non_finite = 0;     ///< NaN or infinite points, removed
  std::vector<std::string> fields;        ///< field names as the file spells them
  std::string format;                     ///< e.g. "pcd binary_compressed", "ply binary_little_endian", "kitti bin"
};

/// Reads by extension (.pcd, .ply, .bin). Intensity comes from intensity / reflectivity / i / remission,
/// ring from ring / line / laser_id, time from t / time / timestamp / offset_time. Time units: integer-typed
/// time fields (Livox offset_time, Ouster t) and floating values above 1e12 are nanoseconds, anything else
/// seconds; absolute stamps (above 1e6 s) are made relative to the earliest point. Non-finite points are
/// dropped and counted in the report. Missing, truncated or corrupt files throw InputError.
PointCloud readPointCloud(const std::filesystem::path& path, const CloudReadOptions& options = {},
                          CloudReadReport* report = nullptr);

/// Parses "x,y,z,intensity,ring" (the --bin-fields option); throws InputError on unknown names.
std::vector<std::string> parseBinFields(const std::string& spec);

enum class PcdEncoding { Ascii, Binary, BinaryCompressed };

/// Writes x y z, then intensity, ring and time where the cloud has them (float32, uint16, float64).
void writePcd(const std::filesystem::path& path, const PointCloud& cloud, PcdEncoding encoding = PcdEncoding::Binary);

/// Binary little-endian PLY with x y z [intensity] and, when `rgb` is given (one per point), red green blue.
void writePly(const std::filesystem::path& path, const PointCloud& cloud,
              const std::vector<std::array<std::uint8_t, 3>>* rgb = nullptr);

}  // namespace raves
