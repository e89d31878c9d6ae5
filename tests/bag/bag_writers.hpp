#pragma once
// Small writers of the recording formats, for tests and the extraction benchmark: ROS 1 bag v2.0 (chunks
// none/bz2/lz4, indexed), MCAP (chunks none/lz4/zstd, with or without summary), and ROS 2 sqlite3 bags; and
// serialisers of the sensor messages in both wire formats.
#include <bzlib.h>
#include <lz4frame.h>
#include <sqlite3.h>
#include <zstd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace raves::test {

enum class Wire { Ros1, Cdr };

/// Serialises fields as the reader expects them: ROS 1 packed, or CDR little-endian with alignment.
class WireWriter {
 public:
  explicit WireWriter(Wire wire) : wire_(wire) {
    if (wire_ == Wire::Cdr) out_ = std::string("\x00\x01\x00\x00", 4);
  }
  template <typename T>
  void put(T v) {
    align(sizeof(T));
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void u8(std::uint8_t v) { put(v); }
  void u32(std::uint32_t v) { put(v); }
  void f64(double v) { put(v); }
  void string(const std::string& s) {
    if (wire_ == Wire::Ros1) {
      u32(std::uint32_t(s.size()));
      out_ += s;
    } else {
      u32(std::uint32_t(s.size() + 1));
      out_ += s;
      out_ += '\0';
    }
  }
  void bytes(const std::string& b) {
    u32(std::uint32_t(b.size()));
    out_ += b;
  }
  void header(std::int64_t stamp_ns, const std::string& frame) {
    if (wire_ == Wire::Ros1) u32(7);  // seq
    u32(std::uint32_t(stamp_ns / 1000000000));
    u32(std::uint32_t(stamp_ns % 1000000000));
    string(frame);
  }
  std::string take() { return std::move(out_); }

 private:
  void align(std::size_t n) {
    if (wire_ == Wire::Ros1) return;
    while ((out_.size() - 4) % n) out_ += '\0';
  }
  Wire wire_;
  std::string out_;
};

/// A PointCloud2 field: name, offset, datatype (7 float32, 8 float64, 4 uint16, 6 uint32, 2 uint8 ...), count.
struct TestField {
  std::string name;
  std::uint32_t offset;
  std::uint8_t datatype;
  std::uint32_t count = 1;
};

/// `row_step` 0: rows packed (point_step * width).
inline std::string pointCloud2(Wire wire, std::int64_t stamp_ns, std::uint32_t width, std::uint32_t height,
                               const std::vector<TestField>& fields, std::uint32_t point_step, const std::string& data,
                               bool big_endian = false, std::uint32_t row_step = 0) {
  WireWriter w(wire);
  w.header(stamp_ns, "lidar");
  w.u32(height);
  w.u32(width);
  w.u32(std::uint32_t(fields.size()));
  for (const auto& f : fields) {
    w.string(f.name);
    w.u32(f.offset);
    w.u8(f.datatype);
    w.u32(f.count);
  }
  w.u8(big_endian);
  w.u32(point_step);
  w.u32(row_step ? row_step : point_step * width);
  w.bytes(data);
  w.u8(0);  // is_dense false
  return w.take();
}

inline std::string rawImage(Wire wire, std::int64_t stamp_ns, std::uint32_t width, std::uint32_t height,
                            const std::string& encoding, std::uint32_t step, const std::string& pixels) {
  WireWriter w(wire);
  w.header(stamp_ns, "camera");
  w.u32(height);
  w.u32(width);
  w.string(encoding);
  w.u8(0);
  w.u32(step);
  w.bytes(pixels);
  return w.take();
}

inline std::string compressedImage(Wire wire, std::int64_t stamp_ns, const std::string& format, const std::string& bytes) {
  WireWriter w(wire);
  w.header(stamp_ns, "camera");
  w.string(format);
  w.bytes(bytes);
  return w.take();
}

inline std::string cameraInfo(Wire wire, std::int64_t stamp_ns, std::uint32_t width, std::uint32_t height,
                              const double (&K)[9], const std::string& model, const std::vector<double>& D) {
  WireWriter w(wire);
  w.header(stamp_ns, "camera");
  w.u32(height);
  w.u32(width);
  w.string(model);
  w.u32(std::uint32_t(D.size()));
  for (double d : D) w.f64(d);
  for (double k : K) w.f64(k);
  for (int i = 0; i < 9; ++i) w.f64(i % 4 == 0 ? 1.0 : 0.0);  // R
  for (int i = 0; i < 12; ++i) w.f64(i < 3 ? K[i] : i >= 4 && i < 7 ? K[i - 1] : i >= 8 && i < 11 ? K[i - 2] : 0.0);
  w.u32(0);
  w.u32(0);
  for (int i = 0; i < 4; ++i) w.u32(0);  // roi
  w.u8(0);
  return w.take();
}

struct LivoxPoint {
  std::uint32_t offset_time;
  float x, y, z;
  std::uint8_t reflectivity, tag, line;
};

inline std::string livoxCustom(Wire wire, std::int64_t stamp_ns, const std::vector<LivoxPoint>& points) {
  WireWriter w(wire);
  w.header(stamp_ns, "livox");
  w.put<std::uint64_t>(std::uint64_t(stamp_ns));
  w.u32(std::uint32_t(points.size()));
  w.u8(1);
  for (int i = 0; i < 3; ++i) w.u8(0);
  w.u32(std::uint32_t(points.size()));
  for (const auto& p : points) {
    w.u32(p.offset_time);
    w.put(p.x);
    w.put(p.y);
    w.put(p.z);
    w.u8(p.reflectivity);
    w.u8(p.tag);
    w.u8(p.line);
  }
  return w.take();
}

/// A message to record: topic, type as the format spells it, recording time, serialised bytes.
struct TestMessage {
  std::string topic, type;
  std::int64_t time_ns;
  std::string data;
};

// ---- compression ----

inline std::string compressBz2(const std::string& in) {
  unsigned int size = unsigned(in.size() + in.size() / 100 + 600);
  std::string out(size, '\0');
  if (BZ2_bzBuffToBuffCompress(out.data(), &size, const_cast<char*>(in.data()), unsigned(in.size()), 9, 0, 0) != BZ_OK)
    throw std::runtime_error("bz2 compression failed");
  out.resize(size);
  return out;
}

inline std::string compressLz4(const std::string& in) {
  std::string out(LZ4F_compressFrameBound(in.size(), nullptr), '\0');
  const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), nullptr);
  if (LZ4F_isError(n)) throw std::runtime_error("lz4 compression failed");
  out.resize(n);
  return out;
}

inline std::string compressZstd(const std::string& in) {
  std::string out(ZSTD_compressBound(in.size()), '\0');
  const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 3);
  if (ZSTD_isError(n)) throw std::runtime_error("zstd compression failed");
  out.resize(n);
  return out;
}

inline std::string compress(const std::string& codec, const std::string& in) {
  if (codec == "bz2") return compressBz2(in);
  if (codec == "lz4") return compressLz4(in);
  if (codec == "zstd") return compressZstd(in);
  return in;
}

// ---- ROS 1 bag v2.0 ----

namespace ros1 {

inline void appendU32(std::string& s, std::uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

inline std::string field(const std::string& name, const std::string& value) {
  std::string f;
  appendU32(f, std::uint32_t(name.size() + 1 + value.size()));
  return f + name + "=" + value;
}
template <typename T>
std::string bin(T v) {
  return std::string(reinterpret_cast<const char*>(&v), sizeof v);
}
inline std::string time(std::int64_t ns) { return bin(std::uint32_t(ns / 1000000000)) + bin(std::uint32_t(ns % 1000000000)); }

inline std::string record(const std::string& header, const std::string& data) {
  std::string r;
  appendU32(r, std::uint32_t(header.size()));
  r += header;
  appendU32(r, std::uint32_t(data.size()));
  return r + data;
}

}  // namespace ros1

/// Streams a ROS 1 bag to disk chunk by chunk (memory holds one chunk), then writes the index.
class Ros1BagWriter {
 public:
  Ros1BagWriter(const std::filesystem::path& path, std::string codec, std::size_t chunk_bytes = 768 * 1024)
      : out_(path, std::ios::binary), codec_(std::move(codec)), chunk_bytes_(chunk_bytes) {
    out_ << "#ROSBAG V2.0\n";
    writeBagHeader(0, 0, 0);
  }
  ~Ros1BagWriter() { if (!closed_) close(); }

  void add(const TestMessage& m) {
    auto [it, added] = connections_.try_emplace(m.topic, Connection{std::uint32_t(connections_.size()), m.type});
    const std::uint32_t conn = it->second.id;
    if (!chunk_connections_.count(conn)) {  // a connection record inside every chunk that uses it, as rosbag does
      chunk_ += connectionRecord(m.topic, it->second);
    }
    chunk_connections_[conn].push_back({m.time_ns, std::uint32_t(chunk_.size())});
    chunk_ += ros1::record(ros1::field("op", ros1::bin<std::uint8_t>(0x02)) + ros1::field("conn", ros1::bin(conn)) +
                               ros1::field("time", ros1::time(m.time_ns)),
                           m.data);
    chunk_start_ = std::min(chunk_start_, m.time_ns);
    chunk_end_ = std::max(chunk_end_, m.time_ns);
    if (chunk_.size() >= chunk_bytes_) flushChunk();
  }

  void close() {
    flushChunk();
    const std::uint64_t index_pos = std::uint64_t(out_.tellp());
    for (const auto& [topic, c] : connections_) out_ << connectionRecord(topic, c);
    for (const auto& info : chunk_infos_) out_ << info;
    out_.seekp(13);
    writeBagHeader(index_pos, std::uint32_t(connections_.size()), std::uint32_t(chunk_infos_.size()));
    out_.close();
    closed_ = true;
  }

 private:
  struct Connection {
    std::uint32_t id;
    std::string type;
  };
  std::string connectionRecord(const std::string& topic, const Connection& c) const {
    const std::string data = ros1::field("topic", topic) + ros1::field("type", c.type) +
                             ros1::field("md5sum", std::string(32, '0')) + ros1::field("message_definition", "");
    return ros1::record(ros1::field("op", ros1::bin<std::uint8_t>(0x07)) + ros1::field("conn", ros1::bin(c.id)) +
                            ros1::field("topic", topic),
                        data);
  }
  void writeBagHeader(std::uint64_t index_pos, std::uint32_t conns, std::uint32_t chunks) {
    const std::string header = ros1::field("op", ros1::bin<std::uint8_t>(0x03)) + ros1::field("index_pos", ros1::bin(index_pos)) +
                               ros1::field("conn_count", ros1::bin(conns)) + ros1::field("chunk_count", ros1::bin(chunks));
    out_ << ros1::record(header, std::string(4096 - header.size() - 8, ' '));
  }
  void flushChunk() {
    if (chunk_connections_.empty()) return;
    const std::uint64_t position = std::uint64_t(out_.tellp());
    out_ << ros1::record(ros1::field("op", ros1::bin<std::uint8_t>(0x05)) + ros1::field("compression", codec_.empty() ? "none" : codec_) +
                             ros1::field("size", ros1::bin(std::uint32_t(chunk_.size()))),
                         compress(codec_, chunk_));
    std::string counts;
    for (const auto& [conn, entries] : chunk_connections_) {
      std::string data;
      for (const auto& [time, offset] : entries) data += ros1::time(time) + ros1::bin(offset);
      out_ << ros1::record(ros1::field("op", ros1::bin<std::uint8_t>(0x04)) + ros1::field("ver", ros1::bin(std::uint32_t(1))) +
                               ros1::field("conn", ros1::bin(conn)) + ros1::field("count", ros1::bin(std::uint32_t(entries.size()))),
                           data);
      counts += ros1::bin(conn) + ros1::bin(std::uint32_t(entries.size()));
    }
    chunk_infos_.push_back(ros1::record(
        ros1::field("op", ros1::bin<std::uint8_t>(0x06)) + ros1::field("ver", ros1::bin(std::uint32_t(1))) +
            ros1::field("chunk_pos", ros1::bin(position)) + ros1::field("start_time", ros1::time(chunk_start_)) +
            ros1::field("end_time", ros1::time(chunk_end_)) +
            ros1::field("count", ros1::bin(std::uint32_t(chunk_connections_.size()))),
        counts));
    chunk_.clear();
    chunk_connections_.clear();
    chunk_start_ = INT64_MAX;
    chunk_end_ = INT64_MIN;
  }

  std::ofstream out_;
  std::string codec_;
  std::size_t chunk_bytes_;
  std::map<std::string, Connection> connections_;
  std::string chunk_;
  std::map<std::uint32_t, std::vector<std::pair<std::int64_t, std::uint32_t>>> chunk_connections_;
  std::int64_t chunk_start_ = INT64_MAX, chunk_end_ = INT64_MIN;
  std::vector<std::string> chunk_infos_;
  bool closed_ = false;
};

inline void writeRos1Bag(const std::filesystem::path& path, const std::vector<TestMessage>& messages,
                         const std::string& codec, std::size_t chunk_bytes = 768 * 1024) {
  Ros1BagWriter writer(path, codec, chunk_bytes);
  for (const auto& m : messages) writer.add(m);
  writer.close();
}

// ---- MCAP ----

namespace mcap {

template <typename T>
std::string bin(T v) {
  return std::string(reinterpret_cast<const char*>(&v), sizeof v);
}
inline std::string str(const std::string& s) { return bin(std::uint32_t(s.size())) + s; }
inline std::string record(std::uint8_t op, const std::string& content) { return bin(op) + bin(std::uint64_t(content.size())) + content; }

}  // namespace mcap

/// `codec`: "" (none), "lz4" or "zstd"; `chunked` false writes messages straight into the data section;
/// `summary` adds channels, chunk indexes, message indexes and statistics.
inline void writeMcap(const std::filesystem::path& path, const std::vector<TestMessage>& messages,
                      const std::string& codec, bool chunked = true, bool summary = true,
                      std::size_t messages_per_chunk = 3) {
  using namespace mcap;
  std::string file = "\x89MCAP0\r\n";
  file += record(0x01, str("ros2") + str("raves-test"));
  std::map<std::string, std::uint16_t> channel_ids;
  std::string definitions;  // schema and channel records
  for (const auto& m : messages)
    if (!channel_ids.count(m.topic)) {
      const auto id = std::uint16_t(channel_ids.size() + 1);
      channel_ids[m.topic] = id;
      definitions += record(0x03, bin(id) + str(m.type) + str("ros2msg") + str(""));
      definitions += record(0x04, bin(id) + bin(id) + str(m.topic) + str("cdr") + bin(std::uint32_t(0)));
    }
  file += definitions;
  std::string chunk_indexes, message_indexes_total;
  std::map<std::uint16_t, std::uint64_t> channel_counts;
  std::int64_t first = INT64_MAX, last = INT64_MIN;
  std::uint32_t chunk_count = 0;
  for (std::size_t begin = 0; begin < messages.size(); begin += chunked ? messages_per_chunk : messages.size()) {
    const std::size_t end = chunked ? std::min(messages.size(), begin + messages_per_chunk) : messages.size();
    std::string records;
    std::map<std::uint16_t, std::string> index_entries;
    std::int64_t start = INT64_MAX, stop = INT64_MIN;
    for (std::size_t i = begin; i < end; ++i) {
      const auto& m = messages[i];
      const std::uint16_t id = channel_ids[m.topic];
      index_entries[id] += bin(std::uint64_t(m.time_ns)) + bin(std::uint64_t(records.size()));
      records += record(0x05, bin(id) + bin(std::uint32_t(i)) + bin(std::uint64_t(m.time_ns)) +
                                  bin(std::uint64_t(m.time_ns)) + m.data);
      start = std::min(start, m.time_ns);
      stop = std::max(stop, m.time_ns);
      ++channel_counts[id];
    }
    first = std::min(first, start);
    last = std::max(last, stop);
    if (!chunked) {
      file += records;
      break;
    }
    const std::string compressed = compress(codec, records);
    const std::uint64_t chunk_start = file.size();
    file += record(0x06, bin(std::uint64_t(start)) + bin(std::uint64_t(stop)) + bin(std::uint64_t(records.size())) +
                             bin(std::uint32_t(0)) + str(codec) + bin(std::uint64_t(compressed.size())) + compressed);
    const std::uint64_t chunk_length = file.size() - chunk_start;
    std::string offsets, indexes;
    for (const auto& [id, entries] : index_entries) {
      offsets += bin(id) + bin(std::uint64_t(file.size() + indexes.size()));
      indexes += record(0x07, bin(id) + bin(std::uint32_t(entries.size())) + entries);
    }
    file += indexes;
    chunk_indexes += record(0x08, bin(std::uint64_t(start)) + bin(std::uint64_t(stop)) + bin(chunk_start) +
                                      bin(chunk_length) + bin(std::uint32_t(offsets.size())) + offsets +
                                      bin(std::uint64_t(indexes.size())) + str(codec) +
                                      bin(std::uint64_t(compressed.size())) + bin(std::uint64_t(records.size())));
    ++chunk_count;
  }
  file += record(0x0F, bin(std::uint32_t(0)));
  std::uint64_t summary_start = 0;
  if (summary) {
    summary_start = file.size();
    std::string counts;
    for (const auto& [id, n] : channel_counts) counts += bin(id) + bin(n);
    file += definitions + chunk_indexes;
    file += record(0x0B, bin(std::uint64_t(messages.size())) + bin(std::uint16_t(channel_ids.size())) +
                             bin(std::uint32_t(channel_ids.size())) + bin(std::uint32_t(0)) + bin(std::uint32_t(0)) +
                             bin(chunk_count) + bin(std::uint64_t(first)) + bin(std::uint64_t(last)) +
                             bin(std::uint32_t(counts.size())) + counts);
  }
  file += record(0x02, bin(summary_start) + bin(std::uint64_t(0)) + bin(std::uint32_t(0)));
  file += "\x89MCAP0\r\n";
  std::ofstream(path, std::ios::binary) << file;
}

// ---- ROS 2 sqlite3 ----

/// A bag directory with metadata.yaml and one .db3 (messages optionally zstd-compressed one by one).
inline void writeRos2Sqlite(const std::filesystem::path& dir, const std::vector<TestMessage>& messages,
                            bool zstd_messages = false) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path db_path = dir / "bag_0.db3";
  std::filesystem::remove(db_path);
  sqlite3* db = nullptr;
  sqlite3_open(db_path.c_str(), &db);
  sqlite3_exec(db,
               "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
               "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
               "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, "
               "data BLOB NOT NULL);",
               nullptr, nullptr, nullptr);
  std::map<std::string, int> ids;
  sqlite3_stmt* topic = nullptr;
  sqlite3_stmt* message = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO topics VALUES(?, ?, ?, 'cdr', '')", -1, &topic, nullptr);
  sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?, ?, ?)", -1, &message, nullptr);
  sqlite3_exec(db, "BEGIN", nullptr, nullptr, nullptr);
  for (const auto& m : messages) {
    if (!ids.count(m.topic)) {
      const int id = int(ids.size() + 1);
      ids[m.topic] = id;
      sqlite3_bind_int(topic, 1, id);
      sqlite3_bind_text(topic, 2, m.topic.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(topic, 3, m.type.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_step(topic);
      sqlite3_reset(topic);
    }
    const std::string data = zstd_messages ? compressZstd(m.data) : m.data;
    sqlite3_bind_int(message, 1, ids[m.topic]);
    sqlite3_bind_int64(message, 2, m.time_ns);
    sqlite3_bind_blob(message, 3, data.data(), int(data.size()), SQLITE_TRANSIENT);
    sqlite3_step(message);
    sqlite3_reset(message);
  }
  sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
  sqlite3_finalize(topic);
  sqlite3_finalize(message);
  sqlite3_close(db);
  std::ofstream(dir / "metadata.yaml") << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
                                       << "  relative_file_paths:\n    - bag_0.db3\n"
                                       << "  compression_format: \"" << (zstd_messages ? "zstd" : "") << "\"\n"
                                       << "  compression_mode: \"" << (zstd_messages ? "MESSAGE" : "") << "\"\n";
}

}  // namespace raves::test
