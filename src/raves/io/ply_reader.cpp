// PLY reader: ascii and binary_little_endian; the vertex element feeds the cloud, other elements are skipped.
#include <algorithm>
#include <limits>

#include "raves/core/error.hpp"
#include "raves/io/cloud_assembler.hpp"
#include "raves/io/cloud_readers.hpp"
#include "raves/io/file_bytes.hpp"
#include "raves/io/scalar_type.hpp"
#include "raves/io/text_tokens.hpp"

namespace raves::io_detail {

namespace {

constexpr std::size_t kMaxHeaderLines = 4096;
constexpr unsigned long long kMaxElementCount = 1ull << 40;

struct PlyProperty {
  std::string name;
  ScalarType type;
  std::optional<ScalarType> list_count;  ///< set for "property list <count type> <item type> name"
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  bool binary = false;
  std::vector<PlyElement> elements;
  std::size_t data_start = 0;
};

PlyHeader parseHeader(const std::string& bytes, const std::string& src) {
  PlyHeader h;
  std::size_t pos = 0;
  bool have_format = false;
  for (std::size_t line_no = 0;; ++line_no) {
    if (pos >= bytes.size() || line_no >= kMaxHeaderLines) throw InputError(src, "PLY header has no end_header");
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    const auto tokens = splitWhitespace(std::string_view(bytes.data() + pos, end - pos));
    pos = std::min(end + 1, bytes.size());
    if (line_no == 0) {
      if (tokens.size() != 1 || tokens[0] != "ply") throw InputError(src, "not a PLY file (no 'ply' magic)");
      continue;
    }
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info") continue;
    if (tokens[0] == "end_header") break;
    if (tokens[0] == "format") {
      if (tokens.size() != 3) throw InputError(src, "PLY header: bad format line");
      if (tokens[1] == "ascii") h.binary = false;
      else if (tokens[1] == "binary_little_endian") h.binary = true;
      else throw InputError(src, "PLY format '" + std::string(tokens[1]) + "' is not supported (ascii or binary_little_endian)");
      have_format = true;
    } else if (tokens[0] == "element") {
      const auto count = tokens.size() == 3 ? parseUnsigned(tokens[2], kMaxElementCount) : std::nullopt;
      if (!count) throw InputError(src, "PLY header: bad element line");
      h.elements.push_back({std::string(tokens[1]), std::size_t(*count), {}});
    } else if (tokens[0] == "property") {
      if (h.elements.empty()) throw InputError(src, "PLY header: property before any element");
      PlyProperty p;
      std::optional<ScalarType> type;
      if (tokens.size() == 5 && tokens[1] == "list") {
        p.list_count = plyScalarType(tokens[2]);
        if (!p.list_count || !p.list_count->isInteger()) throw InputError(src, "PLY header: bad list count type");
        type = plyScalarType(tokens[3]);
        p.name = std::string(tokens[4]);
      } else if (tokens.size() == 3) {
        type = plyScalarType(tokens[1]);
        p.name = std::string(tokens[2]);
      } else {
        throw InputError(src, "PLY header: bad property line");
      }
      if (!type) throw InputError(src, "PLY property '" + p.name + "' has an unknown type");
      p.type = *type;
      h.elements.back().properties.push_back(p);
    } else {
      throw InputError(src, "PLY header: unexpected line '" + std::string(tokens[0].substr(0, 40)) + "'");
    }
  }
  if (!have_format) throw InputError(src, "PLY header has no format line");
  h.data_start = pos;
  return h;
}

/// Walks the body value by value, in either encoding, with every read bounds-checked.
class PlyBody {
 public:
  PlyBody(const std::string& bytes, std::size_t start, bool binary, std::string src)
      : bytes_(bytes), pos_(start), binary_(binary), src_(std::move(src)) {}

  double next(const ScalarType& type) {
    if (binary_) {
      if (bytes_.size() - pos_ < std::size_t(type.size)) throw InputError(src_, "truncated PLY data");
      const double v = type.decode(bytes_.data() + pos_);
      pos_ += type.size;
      return v;
    }
    auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (pos_ < bytes_.size() && space(bytes_[pos_])) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !space(bytes_[pos_])) ++pos_;
    if (pos_ == start) throw InputError(src_, "truncated PLY data");
    const auto v = parseDouble(std::string_view(bytes_.data() + start, pos_ - start));
    if (!v) throw InputError(src_, "PLY data: '" + bytes_.substr(start, std::min<std::size_t>(pos_ - start, 40)) + "' is not a number");
    return *v;
  }
  /// One property's value (a list's values are consumed and the first returned, NaN when empty).
  double property(const PlyProperty& p) {
    if (!p.list_count) return next(p.type);
    const double n = next(*p.list_count);
    if (n < 0 || n > double(bytes_.size())) throw InputError(src_, "PLY data: bad list length");
    double first = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < std::size_t(n); ++k) {
      const double v = next(p.type);
      if (k == 0) first = v;
    }
    return first;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  const std::string& bytes_;
  std::size_t pos_;
  bool binary_;
  std::string src_;
};

}  // namespace

PointCloud readPly(const std::filesystem::path& path, CloudReadReport* report) {
  const std::string src = path.string();
  const std::string bytes = readFileBytes(path);
  const PlyHeader h = parseHeader(bytes, src);
  PlyBody body(bytes, h.data_start, h.binary, src);
  const std::string format = h.binary ? "ply binary_little_endian" : "ply ascii";
  for (const PlyElement& e : h.elements) {
    if (e.name != "vertex") {
      if (e.properties.empty()) continue;  // nothing to consume, however large the count
      for (std::size_t i = 0; i < e.count; ++i)
        for (const auto& p : e.properties) body.property(p);
      continue;
    }
    std::vector<std::string> names;
    for (const auto& p : e.properties) names.push_back(p.name);
    std::vector<FieldRole> roles = assignRoles(names);
    bool integer_time = false;
    for (std::size_t f = 0; f < roles.size(); ++f) {
      if (e.properties[f].list_count) roles[f] = FieldRole::None;
      if (roles[f] == FieldRole::Time) integer_time = e.properties[f].type.isInteger();
    }
    CloudAssembler cloud(src, roles, integer_time);
    // The smallest a vertex can be: its scalars (and list lengths) in binary, a digit and a space each in ascii.
    std::size_t min_vertex_bytes = 0;
    for (const auto& p : e.properties)
      min_vertex_bytes += h.binary ? std::size_t(p.list_count ? p.list_count->size : p.type.size) : 2;
    cloud.reserve(e.count, body.remaining() / std::max<std::size_t>(min_vertex_bytes, 1) + 1);
    std::array<double, kRoleCount> v{};
    for (std::size_t i = 0; i < e.count; ++i) {
      for (std::size_t f = 0; f < roles.size(); ++f) {
        const double value = body.property(e.properties[f]);
        if (roles[f] != FieldRole::None) v[int(roles[f])] = value;
      }
      cloud.add(v);
    }
    return cloud.finish(format, names, report);
  }
  throw InputError(src, "PLY file has no vertex element");
}

}  // namespace raves::io_detail
