// PCD v0.7 reader: ascii, binary (array of structs) and binary_compressed (LZF over a struct of arrays).
#include <liblzf/lzf.h>

#include <cstring>
#include <limits>

#include "raves/core/error.hpp"
#include "raves/io/cloud_assembler.hpp"
#include "raves/io/cloud_readers.hpp"
#include "raves/io/file_bytes.hpp"
#include "raves/io/scalar_type.hpp"
#include "raves/io/text_tokens.hpp"

namespace raves::io_detail {

namespace {

// Limits that no real cloud reaches; they keep a lying header from driving allocations or overflow.
constexpr std::size_t kMaxFields = 256;
constexpr unsigned long long kMaxCount = 1 << 16;
constexpr std::size_t kMaxRecordBytes = 1 << 20;
constexpr unsigned long long kMaxPoints = 1ull << 40;
constexpr std::size_t kMaxHeaderLines = 4096;
// LZF turns 3 input bytes into at most 264 output bytes; a larger claimed ratio is a corrupt header.
constexpr std::size_t kMaxLzfRatio = 100;

struct PcdField {
  std::string name;
  ScalarType type;
  std::size_t count = 1;
  std::size_t offset = 0;  ///< bytes from the record's start
  std::size_t bytes() const { return std::size_t(type.size) * count; }
};

enum class DataKind { Ascii, Binary, Compressed };

struct PcdHeader {
  std::vector<PcdField> fields;
  std::size_t record_bytes = 0;
  std::size_t values_per_point = 0;  ///< sum of COUNT, the number of ascii tokens per line
  std::size_t points = 0;
  DataKind data = DataKind::Ascii;
  std::size_t data_start = 0;  ///< offset of the first data byte
};

PcdHeader parseHeader(const std::string& bytes, const std::string& src) {
  std::vector<std::string_view> names, sizes, types, counts;
  std::optional<unsigned long long> width, height, points;
  std::optional<std::string> data;
  std::size_t pos = 0;
  for (std::size_t line_no = 0; !data; ++line_no) {
    if (pos >= bytes.size()) throw InputError(src, "PCD header ends before its DATA line");
    if (line_no >= kMaxHeaderLines) throw InputError(src, "PCD header has no DATA line");
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    const std::string_view line(bytes.data() + pos, end - pos);
    pos = std::min(end + 1, bytes.size());
    const auto tokens = splitWhitespace(line);
    if (tokens.empty() || tokens[0].front() == '#') continue;
    const std::string key = toLower(tokens[0]);
    const std::vector<std::string_view> args(tokens.begin() + 1, tokens.end());
    auto single = [&](const char* what) {
      if (args.size() != 1) throw InputError(src, std::string("PCD header: ") + what + " needs one value");
      const auto v = parseUnsigned(args[0], std::numeric_limits<unsigned long long>::max());
      if (!v) throw InputError(src, std::string("PCD header: bad ") + what + " '" + std::string(args[0]) + "'");
      if (*v > kMaxPoints) throw InputError(src, std::string("PCD header: ") + what + " " + std::string(args[0]) + " is implausibly large");
      return *v;
    };
    if (key == "fields") names = args;
    else if (key == "size") sizes = args;
    else if (key == "type") types = args;
    else if (key == "count") counts = args;
    else if (key == "width") width = single("WIDTH");
    else if (key == "height") height = single("HEIGHT");
    else if (key == "points") points = single("POINTS");
    else if (key == "data") {
      if (args.size() != 1) throw InputError(src, "PCD header: DATA needs one value");
      data = toLower(args[0]);
    } else if (key != "version" && key != "viewpoint") {
      throw InputError(src, "not a PCD file (unexpected header line '" + std::string(line.substr(0, 40)) + "')");
    }
  }

  PcdHeader h;
  h.data_start = pos;
  if (*data == "ascii") h.data = DataKind::Ascii;
  else if (*data == "binary") h.data = DataKind::Binary;
  else if (*data == "binary_compressed") h.data = DataKind::Compressed;
  else throw InputError(src, "PCD DATA '" + *data + "' is not ascii, binary or binary_compressed");

  if (names.empty()) throw InputError(src, "PCD header has no FIELDS");
  if (names.size() > kMaxFields) throw InputError(src, "PCD header has too many FIELDS");
  if (sizes.size() != names.size() || types.size() != names.size())
    throw InputError(src, "PCD header: SIZE and TYPE must have one entry per field");
  if (!counts.empty() && counts.size() != names.size())
    throw InputError(src, "PCD header: COUNT must have one entry per field");
  for (std::size_t f = 0; f < names.size(); ++f) {
    PcdField field;
    field.name = std::string(names[f]);
    const auto size = parseUnsigned(sizes[f], 8);
    const auto type = (size && types[f].size() == 1) ? pcdScalarType(types[f][0], *size) : std::nullopt;
    if (!type)
      throw InputError(src, "PCD field '" + field.name + "' has unsupported TYPE " + std::string(types[f]) +
                                " SIZE " + std::string(sizes[f]));
    field.type = *type;
    if (!counts.empty()) {
      const auto count = parseUnsigned(counts[f], kMaxCount);
      if (!count || *count == 0) throw InputError(src, "PCD field '" + field.name + "' has a bad COUNT");
      field.count = *count;
    }
    field.offset = h.record_bytes;
    h.record_bytes += field.bytes();
    h.values_per_point += field.count;
    if (h.record_bytes > kMaxRecordBytes) throw InputError(src, "PCD points are implausibly large");
    h.fields.push_back(field);
  }

  if (width && height && *height != 0 && *width > kMaxPoints / *height)
    throw InputError(src, "PCD WIDTH * HEIGHT is implausibly large");
  const std::optional<unsigned long long> wh =
      (width && height) ? std::optional(*width * *height) : std::nullopt;
  if (points && wh && *points != *wh)
    throw InputError(src, "PCD POINTS " + std::to_string(*points) + " differs from WIDTH * HEIGHT " +
                              std::to_string(*wh));
  if (!points && !wh) throw InputError(src, "PCD header has neither POINTS nor WIDTH and HEIGHT");
  h.points = std::size_t(points ? *points : *wh);
  return h;
}

std::string truncatedMessage(std::size_t points, std::size_t needed, std::size_t available) {
  return "truncated: the header declares " + std::to_string(points) + " points (" + std::to_string(needed) +
         " bytes) but only " + std::to_string(available) + " bytes of data follow";
}

}  // namespace

PointCloud readPcd(const std::filesystem::path& path, CloudReadReport* report) {
  const std::string src = path.string();
  const std::string bytes = readFileBytes(path);
  const PcdHeader h = parseHeader(bytes, src);

  std::vector<std::string> names;
  for (const auto& f : h.fields) names.push_back(f.name);
  std::vector<FieldRole> roles = assignRoles(names);
  bool integer_time = false;
  for (std::size_t f = 0; f < roles.size(); ++f) {
    if (roles[f] != FieldRole::None && h.fields[f].count != 1) roles[f] = FieldRole::None;  // arrays feed nothing
    if (roles[f] == FieldRole::Time) integer_time = h.fields[f].type.isInteger();
  }
  CloudAssembler cloud(src, roles, integer_time);
  const std::size_t available = bytes.size() - h.data_start;
  std::array<double, kRoleCount> v{};

  if (h.data == DataKind::Ascii) {
    cloud.reserve(h.points, available / (2 * h.values_per_point) + 1);
    // Token index of each field's first value on a line.
    std::vector<std::size_t> first_token;
    for (std::size_t f = 0, t = 0; f < h.fields.size(); t += h.fields[f].count, ++f) first_token.push_back(t);
    std::size_t pos = h.data_start, read = 0, line_no = 0;
    while (read < h.points) {
      if (pos >= bytes.size())
        throw InputError(src, "truncated: the header declares " + std::to_string(h.points) + " points but " +
                                  std::to_string(read) + " follow");
      std::size_t end = bytes.find('\n', pos);
      if (end == std::string::npos) end = bytes.size();
      const auto tokens = splitWhitespace(std::string_view(bytes.data() + pos, end - pos));
      pos = end + 1;
      ++line_no;
      if (tokens.empty()) continue;
      if (tokens.size() != h.values_per_point)
        throw InputError(src, "PCD data line " + std::to_string(line_no) + " has " + std::to_string(tokens.size()) +
                                  " values, expected " + std::to_string(h.values_per_point));
      for (std::size_t f = 0; f < roles.size(); ++f) {
        if (roles[f] == FieldRole::None) continue;
        const auto value = parseDouble(tokens[first_token[f]]);
        if (!value)
          throw InputError(src, "PCD data line " + std::to_string(line_no) + ": '" +
                                    std::string(tokens[first_token[f]].substr(0, 40)) + "' is not a number");
        v[int(roles[f])] = *value;
      }
      cloud.add(v);
      ++read;
    }
    return cloud.finish("pcd ascii", names, report);
  }

  const std::size_t needed = h.points * h.record_bytes;  // both bounded, so no overflow
  const char* base = bytes.data() + h.data_start;
  std::string decompressed;
  if (h.data == DataKind::Binary) {
    if (available < needed) throw InputError(src, truncatedMessage(h.points, needed, available));
  } else {
    if (available < 8) throw InputError(src, "truncated: binary_compressed data has no size header");
    std::uint32_t compressed_size = 0, uncompressed_size = 0;
    std::memcpy(&compressed_size, base, 4);
    std::memcpy(&uncompressed_size, base + 4, 4);
    if (compressed_size > available - 8)
      throw InputError(src, "truncated: " + std::to_string(compressed_size) + " compressed bytes declared but " +
                                std::to_string(available - 8) + " follow");
    if (uncompressed_size != needed)
      throw InputError(src, "binary_compressed data holds " + std::to_string(uncompressed_size) +
                                " bytes but the header declares " + std::to_string(h.points) + " points (" +
                                std::to_string(needed) + " bytes)");
    if (needed > std::size_t(compressed_size) * kMaxLzfRatio + 1024)
      throw InputError(src, "binary_compressed size header is corrupt (impossible compression ratio)");
    if (needed > 0) {
      decompressed.resize(needed);
      const unsigned got = lzf_decompress(base + 8, compressed_size, decompressed.data(), unsigned(needed));
      if (got != needed) throw InputError(src, "binary_compressed data is corrupt (LZF decompression failed)");
    }
    base = decompressed.data();
  }
  cloud.reserve(h.points, h.points);  // the bytes for every declared point are present
  const bool columns = h.data == DataKind::Compressed;
  for (std::size_t i = 0; i < h.points; ++i) {
    for (std::size_t f = 0; f < roles.size(); ++f) {
      if (roles[f] == FieldRole::None) continue;
      const PcdField& field = h.fields[f];
      const char* p = columns ? base + h.points * field.offset + i * field.bytes() : base + i * h.record_bytes + field.offset;
      v[int(roles[f])] = field.type.decode(p);
    }
    cloud.add(v);
  }
  return cloud.finish(columns ? "pcd binary_compressed" : "pcd binary", names, report);
}

}  // namespace raves::io_detail
