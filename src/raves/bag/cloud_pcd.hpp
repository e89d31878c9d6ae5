#pragma once
// Recorded clouds as PCD files for `extract`. A PointCloud2 whose layout PCD can hold as it is has its rows
// copied (no conversion point by point); any other cloud is converted to a PointCloud and written by writePcd.
// Either file reads back through readPointCloud to the cloud decodeCloud gives.
#include <cstddef>
#include <filesystem>
#include <string>

#include "raves/bag/bag_reader.hpp"
#include "raves/core/point_cloud.hpp"

namespace raves {

/// A recorded cloud message made ready to be written as binary PCD: its rows copied into the file's bytes where
/// PCD holds its layout as it is (little-endian scalar fields in offset order, names without spaces, x y z
/// among them; the file keeps every field, with the padding as fields named "_"), else converted by decodeCloud
/// for writePcd. It owns its data, so it outlives the message (the writing can wait for another thread).
struct CloudPcd {
  bool copied = false;
  std::string bytes;    ///< the whole file, when copied
  PointCloud converted;  ///< otherwise
  std::size_t points = 0;
  /// Throws InputError when the file cannot be written.
  void write(const std::filesystem::path& path) const;
};

/// Throws InputError as decodeCloud does.
CloudPcd cloudPcd(const BagReader& bag, const BagMessage& message);

}  // namespace raves
