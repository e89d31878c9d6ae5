// ROS 1 bag format 2.0: records of (header fields, data); messages grouped in chunks (none, bz2 or lz4), each
// followed by per-connection index records; an index section at the end lists connections and chunk infos.
#include <algorithm>
#include <map>
#include <unordered_map>

#include "raves/bag/bag_file.hpp"
#include "raves/bag/byte_cursor.hpp"
#include "raves/bag/compression.hpp"
#include "raves/bag/format_readers.hpp"

namespace raves::bag_detail {

namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";
enum Op : std::uint8_t { MessageData = 0x02, BagHeader = 0x03, IndexData = 0x04, Chunk = 0x05, ChunkInfo = 0x06, Connection = 0x07 };

/// A record's header fields (name=value pairs) and where its data lies in the enclosing bytes.
struct Record {
  std::map<std::string_view, std::string_view> fields;
  std::uint64_t data_offset = 0;
  std::uint64_t data_size = 0;

  std::string_view field(std::string_view name, ByteCursor& context) const {
    const auto it = fields.find(name);
    if (it == fields.end()) context.fail("a record lacks its '" + std::string(name) + "' field");
    return it->second;
  }
  template <typename T>
  T number(std::string_view name, ByteCursor& context) const {
    const std::string_view bytes = field(name, context);
    if (bytes.size() != sizeof(T)) context.fail("a record's '" + std::string(name) + "' field has the wrong size");
    T v;
    std::memcpy(&v, bytes.data(), sizeof v);
    return v;
  }
  std::uint8_t op(ByteCursor& context) const { return number<std::uint8_t>("op", context); }
};

void parseFields(std::string_view header, Record& record, const std::string& source) {
  ByteCursor cursor(header, source);
  while (!cursor.atEnd()) {
    const std::string_view field = cursor.lengthPrefixed("record header field");
    const auto eq = field.find('=');
    if (eq == std::string_view::npos) cursor.fail("a record header field has no '='");
    record.fields[field.substr(0, eq)] = field.substr(eq + 1);
  }
}

/// The record at the cursor (inside a decompressed chunk); its data is consumed too.
Record nextRecord(ByteCursor& cursor, std::string_view& data) {
  Record record;
  parseFields(cursor.lengthPrefixed("record header"), record, cursor.source());
  data = cursor.lengthPrefixed("record data");
  return record;
}

/// ROS time (u32 seconds, u32 nanoseconds) in nanoseconds.
std::int64_t rosTimeNs(std::string_view bytes, ByteCursor& context) {
  if (bytes.size() != 8) context.fail("a time field has the wrong size");
  ByteCursor time(bytes, context.source());
  const std::uint32_t sec = time.u32("time"), nsec = time.u32("time");
  return std::int64_t(sec) * 1000000000 + nsec;
}

struct ChunkSummary {
  std::uint64_t position = 0;
  std::int64_t start_ns = 0, end_ns = 0;
  std::vector<std::uint32_t> connections;
};

class Ros1Reader final : public BagReader {
 public:
  explicit Ros1Reader(const std::string& path) : BagReader(path), file_(path) {
    if (file_.read(0, kMagic.size(), "the format line") != kMagic)
      throw InputError(source_, "not a ROS 1 bag (format 2.0 expected)");
    std::string header_bytes;
    const Record header = fileRecord(kMagic.size(), header_bytes);
    ByteCursor context(header_bytes, source_);
    if (header.op(context) != BagHeader) context.fail("the bag header record is missing");
    const auto index_pos = header.number<std::uint64_t>("index_pos", context);
    const auto connections = header.number<std::uint32_t>("conn_count", context);
    const auto chunks = header.number<std::uint32_t>("chunk_count", context);
    if (index_pos == 0) throw InputError(source_, "the bag has no index (it was not closed cleanly; run 'rosbag reindex')");
    readIndex(index_pos, connections, chunks);
  }

  std::string format() const override {
    std::string codecs;
    for (const auto& c : codecs_) codecs += (codecs.empty() ? "" : ", ") + c;
    return "ros1 bag v2.0 (" + std::to_string(chunks_.size()) + " chunks: " + (codecs.empty() ? "none" : codecs) + ")";
  }

  void read(const MessageFilter& filter, const std::function<bool(const BagMessage&)>& visit) override {
    std::string header_bytes, compressed;
    for (const ChunkSummary& chunk : chunks_) {
      if (chunk.end_ns < filter.start_ns || chunk.start_ns > filter.end_ns) continue;
      if (!std::any_of(chunk.connections.begin(), chunk.connections.end(), [&](std::uint32_t c) { return wanted(c, filter); }))
        continue;
      const Record record = fileRecord(chunk.position, header_bytes);
      ByteCursor context(header_bytes, source_);
      if (record.op(context) != Chunk) context.fail("a chunk info points at a record that is not a chunk");
      file_.readInto(compressed, record.data_offset, record.data_size, "chunk data");
      decompressChunk(codec(record.field("compression", context), context), compressed,
                 record.number<std::uint32_t>("size", context), chunk_, source_);
      if (!visitChunk(filter, visit)) return;
    }
  }

 private:
  /// The record whose header starts at `offset` in the file; `header_bytes` keeps the header's storage.
  Record fileRecord(std::uint64_t offset, std::string& header_bytes) {
    const std::string length_bytes = file_.read(offset, 4, "a record header length");
    ByteCursor length(length_bytes, source_);
    const std::uint32_t header_size = length.u32("record header length");
    file_.readInto(header_bytes, offset + 4, header_size, "a record header");
    Record record;
    parseFields(header_bytes, record, source_);
    const std::string data_length_bytes = file_.read(offset + 4 + header_size, 4, "a record data length");
    ByteCursor data_length(data_length_bytes, source_);
    record.data_offset = offset + 8 + header_size;
    record.data_size = data_length.u32("record data length");
    if (record.data_size > file_.size() - std::min(file_.size(), record.data_offset))
      throw InputError(source_, "truncated: a record's data runs past the end of the file");
    return record;
  }

  Codec codec(std::string_view name, ByteCursor& context) {
    if (name == "none") return Codec::None;
    if (name == "bz2") return Codec::Bz2;
    if (name == "lz4") return Codec::Lz4;
    context.fail("unknown chunk compression '" + std::string(name) + "'");
  }

  bool wanted(std::uint32_t connection, const MessageFilter& filter) const {
    const auto it = topic_of_.find(connection);
    return it != topic_of_.end() && (filter.topics.empty() || filter.topics.count(it->second->name));
  }

  /// Connections and chunk infos from the index section, then each chunk's index records for exact counts and times.
  void readIndex(std::uint64_t position, std::uint32_t connections, std::uint32_t chunks) {
    std::string header_bytes, data;
    std::unordered_map<std::uint32_t, std::size_t> topic_index;  // connection -> entry in topics_
    for (std::uint32_t i = 0; i < connections; ++i) {
      const Record record = fileRecord(position, header_bytes);
      ByteCursor context(header_bytes, source_);
      if (record.op(context) != Connection) context.fail("the index lists fewer connections than the bag header says");
      const auto id = record.number<std::uint32_t>("conn", context);
      file_.readInto(data, record.data_offset, record.data_size, "connection data");
      Record fields;
      parseFields(data, fields, source_);
      ByteCursor details(data, source_);
      const std::string topic(record.field("topic", context));
      const TopicInfo& entry = topicEntry(topic, std::string(fields.field("type", details)), WireFormat::Ros1);
      topic_index[id] = std::size_t(&entry - topics_.data());
      position = record.data_offset + record.data_size;
    }
    for (std::uint32_t i = 0; i < chunks; ++i) {
      const Record record = fileRecord(position, header_bytes);
      ByteCursor context(header_bytes, source_);
      if (record.op(context) != ChunkInfo) context.fail("the index lists fewer chunks than the bag header says");
      ChunkSummary chunk;
      chunk.position = record.number<std::uint64_t>("chunk_pos", context);
      chunk.start_ns = rosTimeNs(record.field("start_time", context), context);
      chunk.end_ns = rosTimeNs(record.field("end_time", context), context);
      file_.readInto(data, record.data_offset, record.data_size, "chunk info data");
      ByteCursor counts(data, source_);
      const std::uint32_t n = record.number<std::uint32_t>("count", context);
      for (std::uint32_t c = 0; c < n; ++c) {
        chunk.connections.push_back(counts.u32("chunk info connection"));
        counts.u32("chunk info count");
      }
      chunks_.push_back(std::move(chunk));
      position = record.data_offset + record.data_size;
    }
    std::sort(chunks_.begin(), chunks_.end(), [](const auto& a, const auto& b) { return a.position < b.position; });
    for (const ChunkSummary& chunk : chunks_) countChunk(chunk, topic_index);
    std::unordered_map<std::uint32_t, std::string> topic_names;
    for (const auto& [id, index] : topic_index) topic_names[id] = topics_[index].name;
    finishTopics();
    for (const auto& [id, name] : topic_names) topic_of_[id] = findTopic(name);
  }

  /// The index data records after a chunk: each message's connection and time, without decompressing.
  void countChunk(const ChunkSummary& chunk, const std::unordered_map<std::uint32_t, std::size_t>& topic_index) {
    std::string header_bytes, data;
    const Record record = fileRecord(chunk.position, header_bytes);
    ByteCursor context(header_bytes, source_);
    if (record.op(context) != Chunk) context.fail("a chunk info points at a record that is not a chunk");
    const std::string compression(record.field("compression", context));
    if (std::find(codecs_.begin(), codecs_.end(), compression) == codecs_.end()) codecs_.push_back(compression);
    std::uint64_t position = record.data_offset + record.data_size;
    for (std::size_t i = 0; i < chunk.connections.size(); ++i) {
      const Record index = fileRecord(position, header_bytes);
      ByteCursor fields(header_bytes, source_);
      if (index.op(fields) != IndexData) fields.fail("a chunk is not followed by its index records");
      const auto entry = topic_index.find(index.number<std::uint32_t>("conn", fields));
      if (entry == topic_index.end()) fields.fail("an index record names an unknown connection");
      TopicInfo& topic = topics_[entry->second];
      file_.readInto(data, index.data_offset, index.data_size, "index data");
      ByteCursor entries(data, source_);
      const std::uint32_t n = index.number<std::uint32_t>("count", fields);
      for (std::uint32_t m = 0; m < n; ++m) {
        count(topic, rosTimeNs(entries.take(8, "index entry time"), entries));
        entries.u32("index entry offset");
      }
      position = index.data_offset + index.data_size;
    }
  }

  /// The messages of the decompressed chunk in `chunk_`; false when the visitor asked to stop.
  bool visitChunk(const MessageFilter& filter, const std::function<bool(const BagMessage&)>& visit) {
    ByteCursor cursor(chunk_, source_);
    while (!cursor.atEnd()) {
      std::string_view data;
      const Record record = nextRecord(cursor, data);
      if (record.op(cursor) != MessageData) continue;  // connection records repeat what the index says
      const auto topic = topic_of_.find(record.number<std::uint32_t>("conn", cursor));
      if (topic == topic_of_.end()) cursor.fail("a message names an unknown connection");
      const std::int64_t time = rosTimeNs(record.field("time", cursor), cursor);
      if (!filter.wants(topic->second->name, time)) continue;
      if (!visit(BagMessage{topic->second, time, data})) return false;
    }
    return true;
  }

  BagFile file_;
  std::vector<ChunkSummary> chunks_;
  std::vector<std::string> codecs_;
  std::unordered_map<std::uint32_t, const TopicInfo*> topic_of_;
  std::string chunk_;  ///< the current chunk, decompressed (its storage is reused)
};

}  // namespace

std::unique_ptr<BagReader> openRos1Bag(const std::string& path) { return std::make_unique<Ros1Reader>(path); }

}  // namespace raves::bag_detail
