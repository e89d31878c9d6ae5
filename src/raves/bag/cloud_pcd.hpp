#pragma once
// Recorded clouds as PCD files for `extract`. A PointCloud2 whose layout PCD can hold as it is has its rows
// copied (no conversion point by point); any other cloud is converted to a PointCloud and written by writePcd.
// Either file reads back through readPointCloud to the cloud decodeCloud gives.
#include <cstddef>
#include <filesystem>
#include <string>

#include "raves/bag/bag_reader.hpp"
#include "raves/bag/ros_messages.hpp"

namespace raves {

namespace bag_detail {

/// The binary PCD of `m` with its fields as recorded (names, types, offsets; the bytes between and after them
/// as padding fields named "_"), holding every point except those the conversion to PointCloud drops (a
/// non-finite coordinate, intensity, ring or time). False when PCD cannot hold the layout as it is or the
/// message is inconsistent: big-endian, array fields, fields out of offset order or overlapping, names PCD
/// cannot spell, no x, y and z, or too little data (`out` is then unspecified). `points` gets the points kept.
bool recordedCloudPcd(const PointCloud2Msg& m, std::string& out, std::size_t& points);

}  // namespace bag_detail

/// Writes the cloud message as a binary PCD (by recordedCloudPcd where it can, else decodeCloud and writePcd)
/// and returns its point count; `buffer` is storage reused between calls. Throws InputError as decodeCloud does.
std::size_t writeCloudPcd(const BagReader& bag, const BagMessage& message, const std::filesystem::path& path,
                          std::string& buffer);

}  // namespace raves
