// Which reader a recording needs, by what the path is and how the file begins.
#include <filesystem>
#include <fstream>

#include "raves/bag/bag_reader.hpp"
#include "raves/bag/format_readers.hpp"
#include "raves/core/error.hpp"

namespace raves {

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string leadingBytes(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(n, '\0');
  in.read(bytes.data(), std::streamsize(n));
  bytes.resize(std::size_t(in.gcount()));
  return bytes;
}

}  // namespace

bool looksLikeBag(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::filesystem::exists(path / "metadata.yaml", ec);
  const std::string ext = lowerExtension(path);
  return ext == ".bag" || ext == ".mcap" || ext == ".db3";
}

std::unique_ptr<BagReader> openBag(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    if (!std::filesystem::exists(path / "metadata.yaml", ec))
      throw InputError(source, "a directory without metadata.yaml is not a ROS 2 bag");
    return bag_detail::openRos2Directory(source);
  }
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(source, "no such file");
  const std::string head = leadingBytes(source, 16);
  if (head.rfind("#ROSBAG V2.0\n", 0) == 0) return bag_detail::openRos1Bag(source);
  if (head.rfind("#ROSBAG", 0) == 0) throw InputError(source, "only ROS 1 bag format 2.0 is supported");
  if (head.rfind("\x89MCAP", 0) == 0) return bag_detail::openMcap(source);
  if (head.rfind("SQLite format 3", 0) == 0) return bag_detail::openSqlitePart(source, false);
  throw InputError(source, "not a recording (expected a ROS 1 .bag, an MCAP file, a ROS 2 .db3 or bag directory)");
}

}  // namespace raves
