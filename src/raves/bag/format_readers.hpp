#pragma once
// One reader per recording format, each in its own file (internal; openBag chooses among them).
#include <memory>
#include <string>

#include "raves/bag/bag_reader.hpp"

namespace raves::bag_detail {

std::unique_ptr<BagReader> openRos1Bag(const std::string& path);
std::unique_ptr<BagReader> openMcap(const std::string& path);
/// One ROS 2 sqlite3 storage file; `zstd_messages`: each message is a zstd frame (compression_mode MESSAGE).
std::unique_ptr<BagReader> openSqlitePart(const std::string& path, bool zstd_messages);
/// A ROS 2 bag directory: metadata.yaml and the storage files it lists (sqlite3 or mcap), read in order.
std::unique_ptr<BagReader> openRos2Directory(const std::string& path);

}  // namespace raves::bag_detail
