// MCAP: opcode + length records between two magic strings; messages in the data section, usually inside
// chunks (none, lz4 frame or zstd); an optional summary section (channels, chunk indexes, statistics) and the
// message indexes after each chunk give counts and times without decompressing anything.
#include <algorithm>
#include <optional>
#include <unordered_map>

#include "raves/bag/bag_file.hpp"
#include "raves/bag/byte_cursor.hpp"
#include "raves/bag/compression.hpp"
#include "raves/bag/format_readers.hpp"

namespace raves::bag_detail {

namespace {

constexpr std::string_view kMagic = "\x89MCAP0\r\n";
enum Op : std::uint8_t {
  Header = 0x01, Footer = 0x02, Schema = 0x03, Channel = 0x04, Message = 0x05, Chunk = 0x06,
  MessageIndex = 0x07, ChunkIndex = 0x08, Statistics = 0x0B, DataEnd = 0x0F
};
constexpr std::uint64_t kRecordHead = 9;   // opcode u8 + length u64
constexpr std::uint64_t kFooterSize = kRecordHead + 20;

struct ChannelInfo {
  std::string topic, type;
  WireFormat wire = WireFormat::Other;
};

class McapReader final : public BagReader {
 public:
  explicit McapReader(const std::string& path) : BagReader(path), file_(path) {
    if (file_.size() < 2 * kMagic.size() || file_.read(0, kMagic.size(), "the magic") != kMagic)
      throw InputError(source_, "not an MCAP file (no MCAP magic at the start)");
    if (file_.read(file_.size() - kMagic.size(), kMagic.size(), "the closing magic") != kMagic)
      throw InputError(source_, "truncated: the file does not end with the MCAP magic (it was not closed; "
                                "'mcap recover' can repair it)");
    if (!countFromSummary()) countByReading();
    finishTopics();
    topics_final_ = true;
  }

  std::string format() const override {
    std::string codecs;
    for (const auto& c : codecs_) codecs += (codecs.empty() ? "" : ", ") + (c.empty() ? std::string("none") : c);
    return "mcap (" + (codecs.empty() ? std::string("no chunks") : codecs + " chunks") + ")";
  }

  void read(const MessageFilter& filter, const std::function<bool(const BagMessage&)>& visit) override {
    walk(filter, [&](std::uint16_t channel, std::int64_t time, std::string_view data) {
      const TopicInfo* topic = topicOf(channel);
      if (!filter.wants(topic->name, time)) return true;
      return visit(BagMessage{topic, time, data});
    });
  }

 private:
  const TopicInfo* topicOf(std::uint16_t channel) {
    if (const auto known = topic_of_.find(channel); known != topic_of_.end()) return known->second;
    const auto it = channels_.find(channel);
    const TopicInfo* topic = it == channels_.end() ? nullptr : findTopic(it->second.topic);
    if (!topic) throw InputError(source_, "a message names channel " + std::to_string(channel) + ", which the summary lacks");
    return topic_of_[channel] = topic;
  }

  // ---- records ----

  void addSchema(ByteCursor& c) {
    const std::uint16_t id = c.u16("schema id");
    schemas_[id] = std::string(c.lengthPrefixed("schema name"));
  }

  void addChannel(ByteCursor& c) {
    const std::uint16_t id = c.u16("channel id");
    const std::uint16_t schema = c.u16("channel schema id");
    ChannelInfo channel;
    channel.topic = std::string(c.lengthPrefixed("channel topic"));
    const std::string_view encoding = c.lengthPrefixed("channel message encoding");
    channel.wire = encoding == "cdr" ? WireFormat::Cdr : encoding == "ros1" ? WireFormat::Ros1 : WireFormat::Other;
    const auto name = schemas_.find(schema);
    if (schema != 0 && name == schemas_.end()) c.fail("channel " + channel.topic + " names an unknown schema");
    channel.type = schema == 0 ? std::string(encoding) : name->second;
    if (channel.wire == WireFormat::Other) channel.type += " (" + std::string(encoding) + " encoded)";
    if (!topics_final_) topicEntry(channel.topic, channel.type, channel.wire);
    channels_[id] = std::move(channel);
  }

  /// Records in `bytes` (a decompressed chunk): schemas, channels and messages.
  template <typename OnMessage>
  bool walkChunkRecords(std::string_view bytes, OnMessage& on_message) {
    ByteCursor c(bytes, source_);
    while (!c.atEnd()) {
      const std::uint8_t op = c.u8("record opcode");
      ByteCursor record(c.take(c.u64("record length"), "record"), source_);
      if (op == Schema) addSchema(record);
      else if (op == Channel) addChannel(record);
      else if (op == Message && !message(record, on_message)) return false;
    }
    return true;
  }

  template <typename OnMessage>
  bool message(ByteCursor& record, OnMessage& on_message) {
    const std::uint16_t channel = record.u16("message channel");
    record.u32("message sequence");
    const std::uint64_t log_time = record.u64("message log time");
    record.u64("message publish time");
    return on_message(channel, std::int64_t(log_time), record.take(record.remaining(), "message data"));
  }

  /// Every record of the data section in file order; chunks outside the filter's times are skipped unread.
  template <typename OnMessage>
  void walk(const MessageFilter& filter, OnMessage on_message) {
    std::uint64_t offset = kMagic.size();
    std::string content, compressed;
    const std::uint64_t end = file_.size() - kMagic.size();
    while (offset < end) {
      const std::string head_bytes = file_.read(offset, kRecordHead, "a record header");
      ByteCursor head(head_bytes, source_);
      const std::uint8_t op = head.u8("record opcode");
      const std::uint64_t length = head.u64("record length");
      const std::uint64_t body = offset + kRecordHead;
      if (length > end - std::min(end, body)) throw InputError(source_, "truncated: a record runs past the end of the file");
      offset = body + length;
      if (op == DataEnd || op == Footer) return;
      if (op == Schema || op == Channel || op == Message) {
        file_.readInto(content, body, length, "a record");
        ByteCursor record(content, source_);
        if (op == Schema) addSchema(record);
        else if (op == Channel) addChannel(record);
        else if (!message(record, on_message)) return;
      } else if (op == Chunk) {
        if (!chunk(body, length, filter, compressed, content, on_message)) return;
      }
    }
    throw InputError(source_, "truncated: the file ends without a data-end record or footer");
  }

  template <typename OnMessage>
  bool chunk(std::uint64_t body, std::uint64_t length, const MessageFilter& filter, std::string& compressed,
             std::string& records, OnMessage& on_message) {
    const std::uint64_t fixed = std::min<std::uint64_t>(length, 32 + 4096);  // times, sizes, crc, compression name
    const std::string head_bytes = file_.read(body, fixed, "a chunk header");
    ByteCursor head(head_bytes, source_);
    const auto start = std::int64_t(head.u64("chunk start time")), stop = std::int64_t(head.u64("chunk end time"));
    const std::uint64_t uncompressed = head.u64("chunk uncompressed size");
    head.u32("chunk crc");
    const std::string compression(head.lengthPrefixed("chunk compression"));
    const std::uint64_t records_size = head.u64("chunk records length");
    const std::uint64_t records_at = body + head.position();
    if (records_size > length - head.position()) throw InputError(source_, "a chunk's records run past the chunk");
    noteCodec(compression);
    if (stop < filter.start_ns || start > filter.end_ns) return true;
    const Codec codec = compression.empty() ? Codec::None : compression == "lz4" ? Codec::Lz4
                        : compression == "zstd" ? Codec::Zstd : throw InputError(source_, "unknown chunk compression '" + compression + "'");
    file_.readInto(compressed, records_at, records_size, "chunk records");
    decompressChunk(codec, compressed, uncompressed, records, source_);
    return walkChunkRecords(records, on_message);
  }

  // ---- counts and times ----

  void countByReading() {
    topics_.clear();  // anything a summary began to count
    channels_.clear();
    schemas_.clear();
    walk(MessageFilter{}, [&](std::uint16_t channel, std::int64_t time, std::string_view) {
      const auto it = channels_.find(channel);
      if (it == channels_.end()) throw InputError(source_, "a message names an unknown channel");
      count(topicEntry(it->second.topic, it->second.type, it->second.wire), time);
      return true;
    });
  }

  /// Channels from the summary and counts from the message indexes; false when the file lacks them, or when
  /// they disagree with its statistics (then every message is read instead).
  bool countFromSummary() {
    if (file_.size() < 2 * kMagic.size() + kFooterSize) return false;
    const std::string footer_bytes = file_.read(file_.size() - kMagic.size() - kFooterSize, kFooterSize, "the footer");
    ByteCursor footer(footer_bytes, source_);
    if (footer.u8("footer opcode") != Footer || footer.u64("footer length") != 20) return false;
    const std::uint64_t summary_start = footer.u64("summary start");
    const std::uint64_t summary_end = file_.size() - kMagic.size() - kFooterSize;
    if (summary_start == 0 || summary_start > summary_end) return false;
    const std::string summary = file_.read(summary_start, summary_end - summary_start, "the summary");
    ByteCursor c(summary, source_);
    std::optional<std::uint64_t> stated_total;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> index_ranges;
    while (!c.atEnd()) {
      const std::uint8_t op = c.u8("record opcode");
      ByteCursor record(c.take(c.u64("record length"), "summary record"), source_);
      if (op == Schema) addSchema(record);
      else if (op == Channel) addChannel(record);
      else if (op == Statistics) stated_total = record.u64("message count");
      else if (op == ChunkIndex) index_ranges.push_back(chunkIndex(record));
    }
    if (index_ranges.empty() && stated_total.value_or(1) != 0) return false;
    std::uint64_t total = 0;
    std::string bytes;
    for (const auto& [at, size] : index_ranges) {
      file_.readInto(bytes, at, size, "message indexes");
      total += countIndexes(bytes);
    }
    if (stated_total && *stated_total != total) return false;
    return true;
  }

  /// Where a chunk's message indexes lie; notes its compression.
  std::pair<std::uint64_t, std::uint64_t> chunkIndex(ByteCursor& record) {
    record.skip(16, "chunk index times");
    const std::uint64_t chunk_start = record.u64("chunk index offset"), chunk_length = record.u64("chunk index length");
    record.skip(record.u32("chunk index message index offsets"), "chunk index message index offsets");
    const std::uint64_t index_length = record.u64("chunk index message index length");
    noteCodec(std::string(record.lengthPrefixed("chunk index compression")));
    if (chunk_start > file_.size() || chunk_length > file_.size() - chunk_start)
      record.fail("a chunk index points past the end of the file");
    return {chunk_start + chunk_length, index_length};
  }

  std::uint64_t countIndexes(std::string_view bytes) {
    ByteCursor c(bytes, source_);
    std::uint64_t total = 0;
    while (!c.atEnd()) {
      const std::uint8_t op = c.u8("record opcode");
      ByteCursor record(c.take(c.u64("record length"), "message index"), source_);
      if (op != MessageIndex) continue;
      const auto channel = channels_.find(record.u16("message index channel"));
      if (channel == channels_.end()) record.fail("a message index names an unknown channel");
      TopicInfo& topic = topicEntry(channel->second.topic, channel->second.type, channel->second.wire);
      ByteCursor entries(record.lengthPrefixed("message index entries"), source_);
      while (!entries.atEnd()) {
        count(topic, std::int64_t(entries.u64("message index time")));
        entries.u64("message index offset");
        ++total;
      }
    }
    return total;
  }

  void noteCodec(const std::string& codec) {
    if (std::find(codecs_.begin(), codecs_.end(), codec) == codecs_.end()) codecs_.push_back(codec);
  }

  BagFile file_;
  std::unordered_map<std::uint16_t, std::string> schemas_;
  std::unordered_map<std::uint16_t, ChannelInfo> channels_;
  std::unordered_map<std::uint16_t, const TopicInfo*> topic_of_;
  std::vector<std::string> codecs_;
  bool topics_final_ = false;  ///< topics_ is sorted and messages point into it: channels add no entries
};

}  // namespace

std::unique_ptr<BagReader> openMcap(const std::string& path) { return std::make_unique<McapReader>(path); }

}  // namespace raves::bag_detail
