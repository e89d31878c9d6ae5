#pragma once
// A recording (ROS 1 .bag, ROS 2 sqlite3 bag directory or .db3, MCAP) read without ROS: its topics, and its
// messages streamed one at a time so that a recording of any size is never held in memory.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace raves {

/// How a message's bytes are laid out.
enum class WireFormat { Ros1, Cdr, Other /* an MCAP encoding such as json or protobuf, not decoded */ };

struct TopicInfo {
  std::string name;
  std::string type;  ///< as recorded: "sensor_msgs/PointCloud2" (ROS 1) or "sensor_msgs/msg/PointCloud2" (ROS 2)
  WireFormat wire = WireFormat::Ros1;
  std::uint64_t count = 0;
  std::int64_t first_ns = 0;  ///< recording (receive) times of the first and last message
  std::int64_t last_ns = 0;
};

/// One message, valid only during the visit that receives it.
struct BagMessage {
  const TopicInfo* topic = nullptr;
  std::int64_t time_ns = 0;  ///< recording time
  std::string_view data;     ///< the serialised message (for CDR, with its 4-byte encapsulation header)
};

/// Which messages a read visits: topics (empty: all) and recording times in [start_ns, end_ns].
struct MessageFilter {
  std::set<std::string> topics;
  std::int64_t start_ns = INT64_MIN;
  std::int64_t end_ns = INT64_MAX;

  bool wants(const std::string& topic, std::int64_t time_ns) const {
    return time_ns >= start_ns && time_ns <= end_ns && (topics.empty() || topics.count(topic) > 0);
  }
};

class BagReader {
 public:
  virtual ~BagReader() = default;
  /// The file (or directory) the recording came from; every error names it.
  const std::string& source() const { return source_; }
  /// "ros1 bag (lz4 chunks)", "ros2 sqlite3", "mcap (zstd chunks)", ...
  virtual std::string format() const = 0;
  /// Every topic with its type, message count and first and last times, sorted by name.
  const std::vector<TopicInfo>& topics() const { return topics_; }
  /// The topic's description, or nothing when the recording has no such topic.
  const TopicInfo* findTopic(const std::string& name) const;
  std::int64_t startNs() const;  ///< earliest message time (0 for an empty recording)
  std::int64_t endNs() const;
  /// Visits the messages the filter wants in recording order within each file (chunk after chunk); `visit`
  /// returns false to stop early. Throws InputError naming the source on truncated or corrupt data.
  virtual void read(const MessageFilter& filter, const std::function<bool(const BagMessage&)>& visit) = 0;

 protected:
  explicit BagReader(std::string source) : source_(std::move(source)) {}
  /// The entry for a topic while topics() is being built (added on first use; a topic recorded by several
  /// publishers is one entry). A second type for the same topic is an InputError.
  TopicInfo& topicEntry(const std::string& name, const std::string& type, WireFormat wire);
  /// Counts one message into its entry.
  static void count(TopicInfo& topic, std::int64_t time_ns);
  /// Sorts topics() by name; entries must not be added afterwards (messages point into them).
  void finishTopics();
  std::string source_;
  std::vector<TopicInfo> topics_;
};

/// Opens a recording by what it is: a directory with metadata.yaml (ROS 2), a .db3 file, a .mcap file or a
/// ROS 1 .bag (recognised by their leading bytes). Throws InputError naming the path when it is none of these.
std::unique_ptr<BagReader> openBag(const std::filesystem::path& path);

/// Whether the path looks like a recording openBag accepts (by extension, or a directory with metadata.yaml).
bool looksLikeBag(const std::filesystem::path& path);

}  // namespace raves
