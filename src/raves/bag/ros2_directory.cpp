// A ROS 2 bag directory: metadata.yaml names the storage (sqlite3 or mcap), its files and their compression.
// A bag split into several files reads as one recording.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "raves/bag/format_readers.hpp"
#include "raves/core/error.hpp"

namespace raves::bag_detail {

namespace {

/// Several storage files as one recording: topics merged by name, messages file after file.
class SplitBag final : public BagReader {
 public:
  SplitBag(const std::string& source, std::vector<std::unique_ptr<BagReader>> parts, std::string storage)
      : BagReader(source), parts_(std::move(parts)), storage_(std::move(storage)) {
    for (const auto& part : parts_)
      for (const TopicInfo& t : part->topics()) {
        TopicInfo& merged = topicEntry(t.name, t.type, t.wire);
        if (t.count == 0) continue;
        merged.first_ns = merged.count ? std::min(merged.first_ns, t.first_ns) : t.first_ns;
        merged.last_ns = merged.count ? std::max(merged.last_ns, t.last_ns) : t.last_ns;
        merged.count += t.count;
      }
    finishTopics();
  }

  std::string format() const override {
    return "ros2 bag directory, " + storage_ + " storage, " + std::to_string(parts_.size()) + " file(s): " +
           parts_.front()->format();
  }

  void read(const MessageFilter& filter, const std::function<bool(const BagMessage&)>& visit) override {
    for (const auto& part : parts_) {
      std::map<const TopicInfo*, const TopicInfo*> ours;
      bool stopped = false;
      part->read(filter, [&](const BagMessage& m) {
        const TopicInfo*& topic = ours[m.topic];
        if (!topic) topic = findTopic(m.topic->name);
        stopped = !visit(BagMessage{topic, m.time_ns, m.data});
        return !stopped;
      });
      if (stopped) return;
    }
  }

 private:
  std::vector<std::unique_ptr<BagReader>> parts_;
  std::string storage_;
};

}  // namespace

std::unique_ptr<BagReader> openRos2Directory(const std::string& path) {
  const std::filesystem::path dir(path), metadata_path = dir / "metadata.yaml";
  const std::string metadata_source = metadata_path.string();
  YAML::Node info;
  try {
    info = YAML::LoadFile(metadata_source)["rosbag2_bagfile_information"];
  } catch (const YAML::Exception& e) {
    throw InputError(metadata_source, "cannot read: " + e.msg);
  }
  if (!info || !info.IsMap()) throw InputError(metadata_source, "no rosbag2_bagfile_information");
  try {
    const std::string storage = info["storage_identifier"].as<std::string>("sqlite3");
    const std::string compression = info["compression_format"].as<std::string>("");
    const std::string mode = info["compression_mode"].as<std::string>("");
    const bool zstd_messages = !compression.empty() && (mode == "MESSAGE" || mode == "message");
    if (!compression.empty() && compression != "zstd")
      throw InputError(metadata_source, "unsupported compression '" + compression + "'");
    if (!compression.empty() && !zstd_messages)
      throw InputError(metadata_source, "the bag is compressed file by file; decompress it first ('ros2 bag decompress')");
    if (storage != "sqlite3" && storage != "mcap")
      throw InputError(metadata_source, "unsupported storage '" + storage + "' (sqlite3 or mcap)");
    std::vector<std::unique_ptr<BagReader>> parts;
    for (const auto& file : info["relative_file_paths"]) {
      const std::string part = (dir / file.as<std::string>()).string();
      parts.push_back(storage == "mcap" ? openMcap(part) : openSqlitePart(part, zstd_messages));
    }
    if (parts.empty()) throw InputError(metadata_source, "relative_file_paths lists no storage files");
    return std::make_unique<SplitBag>(path, std::move(parts), storage);
  } catch (const YAML::Exception& e) {
    throw InputError(metadata_source, "malformed: " + e.msg);
  }
}

}  // namespace raves::bag_detail
