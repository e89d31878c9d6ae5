// One ROS 2 sqlite3 storage file (.db3): a topics table and a messages table of (topic_id, timestamp, data).
#include <sqlite3.h>

#include <algorithm>
#include <unordered_map>

#include "raves/bag/compression.hpp"
#include "raves/bag/format_readers.hpp"
#include "raves/core/error.hpp"

namespace raves::bag_detail {

namespace {

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& source) : source_(source) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
      throw InputError(source_, std::string("not a ROS 2 bag database: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  /// Advances to the next row; false after the last. A corrupt database is an InputError.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw InputError(source_, std::string("cannot read the database: ") + sqlite3_errmsg(sqlite3_db_handle(stmt_)));
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(stmt_, column);
    return p ? reinterpret_cast<const char*>(p) : "";
  }
  std::string_view blob(int column) const {
    const void* p = sqlite3_column_blob(stmt_, column);
    return {static_cast<const char*>(p), std::size_t(sqlite3_column_bytes(stmt_, column))};
  }
  void bind(int index, std::int64_t value) { sqlite3_bind_int64(stmt_, index, value); }

 private:
  const std::string& source_;
  sqlite3_stmt* stmt_ = nullptr;
};

class SqliteReader final : public BagReader {
 public:
  SqliteReader(const std::string& path, bool zstd_messages) : BagReader(path), zstd_messages_(zstd_messages) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      const std::string reason = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw InputError(path, "cannot open the database: " + reason);
    }
    try {
      readTopics();
    } catch (...) {
      sqlite3_close(db_);
      throw;
    }
  }
  ~SqliteReader() override { sqlite3_close(db_); }

  std::string format() const override {
    return std::string("ros2 sqlite3") + (zstd_messages_ ? " (zstd-compressed messages)" : "");
  }

  void read(const MessageFilter& filter, const std::function<bool(const BagMessage&)>& visit) override {
    std::string sql = "SELECT topic_id, timestamp, data FROM messages WHERE timestamp >= ?1 AND timestamp <= ?2";
    if (!filter.topics.empty()) {
      std::string ids;
      for (const auto& [id, topic] : topic_of_)
        if (filter.topics.count(topic->name)) {
          if (!ids.empty()) ids += ',';
          ids += std::to_string(id);
        }
      if (ids.empty()) return;
      sql += " AND topic_id IN (" + ids + ")";
    }
    Statement rows(db_, sql + " ORDER BY id", source_);
    rows.bind(1, filter.start_ns);
    rows.bind(2, filter.end_ns);
    std::string decompressed;
    while (rows.step()) {
      const auto topic = topic_of_.find(rows.integer(0));
      if (topic == topic_of_.end()) throw InputError(source_, "a message names an unknown topic id");
      std::string_view data = rows.blob(2);
      if (zstd_messages_) {
        decompress(Codec::Zstd, data, zstdFrameSize(data, source_), decompressed, source_);
        data = decompressed;
      }
      if (!visit(BagMessage{topic->second, rows.integer(1), data})) return;
    }
  }

 private:
  void readTopics() {
    std::unordered_map<std::int64_t, std::size_t> index;
    Statement topics(db_, "SELECT id, name, type, serialization_format FROM topics", source_);
    while (topics.step()) {
      const std::string format = topics.text(3);
      const WireFormat wire = format == "cdr" ? WireFormat::Cdr : format == "ros1" ? WireFormat::Ros1 : WireFormat::Other;
      std::string type = topics.text(2);
      if (wire == WireFormat::Other) type += " (" + format + " encoded)";
      const TopicInfo& entry = topicEntry(topics.text(1), type, wire);
      index[topics.integer(0)] = std::size_t(&entry - topics_.data());
    }
    Statement counts(db_, "SELECT topic_id, COUNT(*), MIN(timestamp), MAX(timestamp) FROM messages GROUP BY topic_id",
                     source_);
    while (counts.step()) {
      const auto it = index.find(counts.integer(0));
      if (it == index.end()) throw InputError(source_, "messages name an unknown topic id");
      TopicInfo& topic = topics_[it->second];  // two ids of one topic add up
      topic.first_ns = topic.count ? std::min(topic.first_ns, counts.integer(2)) : counts.integer(2);
      topic.last_ns = topic.count ? std::max(topic.last_ns, counts.integer(3)) : counts.integer(3);
      topic.count += std::uint64_t(counts.integer(1));
    }
    std::unordered_map<std::int64_t, std::string> names;
    for (const auto& [id, i] : index) names[id] = topics_[i].name;
    finishTopics();
    for (const auto& [id, name] : names) topic_of_[id] = findTopic(name);
  }

  sqlite3* db_ = nullptr;
  bool zstd_messages_;
  std::unordered_map<std::int64_t, const TopicInfo*> topic_of_;
};

}  // namespace

std::unique_ptr<BagReader> openSqlitePart(const std::string& path, bool zstd_messages) {
  return std::make_unique<SqliteReader>(path, zstd_messages);
}

}  // namespace raves::bag_detail
