#include "raves/bag/cloud_pcd.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "raves/bag/bag_messages.hpp"
#include "raves/bag/ros_messages.hpp"
#include "raves/io/cloud_assembler.hpp"
#include "raves/io/file_bytes.hpp"
#include "raves/io/pcd_header.hpp"

namespace raves {

using namespace bag_detail;

namespace {

std::optional<io_detail::ScalarType> scalarType(std::uint8_t datatype) {
  using T = io_detail::ScalarType;
  static constexpr T kTypes[] = {{T::Signed, 1}, {T::Unsigned, 1}, {T::Signed, 2}, {T::Unsigned, 2},
                                 {T::Signed, 4}, {T::Unsigned, 4}, {T::Float, 4},  {T::Float, 8}};
  if (datatype < 1 || datatype > 8) return std::nullopt;
  return kTypes[datatype - 1];
}

/// A name PCD's whitespace-separated FIELDS line can carry.
bool pcdName(const std::string& name) {
  return !name.empty() && name.front() != '#' &&
         std::all_of(name.begin(), name.end(), [](char c) { return std::isgraph(static_cast<unsigned char>(c)); });
}

// The limits readPcd accepts (fields, one COUNT, one record).
constexpr std::size_t kMaxPcdFields = 256, kMaxPcdCount = 1 << 16, kMaxPcdRecord = 1 << 20;

/// A floating field that feeds a channel: a point with a non-finite value there is dropped, as CloudAssembler
/// drops it; float64 coordinates and intensity also beyond float's range.
struct FiniteCheck {
  std::uint32_t offset;
  bool f64;
  bool float_range;
};

bool keeps(const char* point, const std::vector<FiniteCheck>& checks) {
  for (const FiniteCheck& c : checks) {
    if (!c.f64) {
      float v;
      std::memcpy(&v, point + c.offset, 4);
      if (!std::isfinite(v)) return false;
    } else {
      double v;
      std::memcpy(&v, point + c.offset, 8);
      if (!std::isfinite(v) || (c.float_range && std::abs(v) > double(std::numeric_limits<float>::max()))) return false;
    }
  }
  return true;
}

/// The binary PCD of `m` with its fields as recorded (names, types, offsets; the bytes between and after them
/// as padding fields named "_"), holding every point except those the conversion to PointCloud drops (a
/// non-finite coordinate, intensity, ring or time). False when PCD cannot hold the layout as it is or the
/// message is inconsistent: big-endian, array fields, fields out of offset order or overlapping, names PCD
/// cannot spell, no x, y and z, or too little data (`out` is then unspecified). `points` gets the points kept.
bool recordedCloudPcd(const PointCloud2Msg& m, std::string& out, std::size_t& points) {
  using io_detail::FieldRole;
  if (m.is_bigendian || m.point_step == 0 || m.point_step > kMaxPcdRecord) return false;
  std::vector<io_detail::PcdFieldSpec> specs;
  std::vector<std::string> names;
  std::vector<io_detail::ScalarType> types;
  std::uint64_t end = 0;  // of the previous field
  const auto pad = [&](std::uint64_t bytes) {
    if (bytes > 0) specs.push_back({"_", {io_detail::ScalarType::Unsigned, 1}, std::size_t(bytes)});
    return bytes <= kMaxPcdCount;
  };
  for (const PointFieldMsg& f : m.fields) {
    const auto type = scalarType(f.datatype);
    if (!type || f.count != 1 || !pcdName(f.name) || f.offset < end || !pad(f.offset - end)) return false;
    specs.push_back({f.name, *type});
    names.push_back(f.name);
    types.push_back(*type);
    end = std::uint64_t(f.offset) + type->size;
  }
  if (end > m.point_step || !pad(m.point_step - end) || specs.size() > kMaxPcdFields) return false;

  const std::vector<FieldRole> roles = io_detail::assignRoles(names);
  std::vector<FiniteCheck> checks;
  int coordinates = 0;
  for (std::size_t f = 0; f < roles.size(); ++f) {
    const FieldRole r = roles[f];
    if (r == FieldRole::X || r == FieldRole::Y || r == FieldRole::Z) ++coordinates;
    if (r != FieldRole::None && types[f].kind == io_detail::ScalarType::Float)
      checks.push_back({m.fields[f].offset, types[f].size == 8, r <= FieldRole::Intensity});
  }
  if (coordinates != 3) return false;

  const std::uint64_t row_bytes = std::uint64_t(m.width) * m.point_step;
  if (m.width > 0 && m.height > 0 &&
      (m.row_step < row_bytes || std::uint64_t(m.height - 1) * m.row_step + row_bytes > m.data.size()))
    return false;

  // Runs of kept points, each copied with one memcpy.
  std::vector<std::pair<const char*, std::size_t>> runs;
  points = 0;
  for (std::uint32_t row = 0; row < m.height && m.width > 0; ++row) {
    const char* first = m.data.data() + std::size_t(row) * m.row_step;
    const char* run = nullptr;
    for (std::uint32_t col = 0; col < m.width; ++col) {
      const char* point = first + std::size_t(col) * m.point_step;
      if (keeps(point, checks)) {
        if (!run) run = point;
        ++points;
      } else if (run) {
        runs.emplace_back(run, std::size_t(point - run));
        run = nullptr;
      }
    }
    if (run) runs.emplace_back(run, std::size_t(first + row_bytes - run));
  }
  out.assign(io_detail::pcdHeader(specs, points, "binary"));
  out.reserve(out.size() + points * m.point_step);
  for (const auto& [bytes, size] : runs) out.append(bytes, size);
  return true;
}

}  // namespace

void CloudPcd::write(const std::filesystem::path& path) const {
  if (copied) io_detail::writeFileBytes(path, bytes);
  else writePcd(path, converted);
}

CloudPcd cloudPcd(const BagReader& bag, const BagMessage& message) {
  CloudPcd pcd;
  if (isPointCloud2(message.topic->type)) {
    const auto in = makeWireReader(message.topic->wire, message.data, bag.source() + ": topic " + message.topic->name);
    pcd.copied = recordedCloudPcd(readPointCloud2(*in), pcd.bytes, pcd.points);
  }
  if (!pcd.copied) {
    pcd.converted = decodeCloud(bag, message).cloud;
    pcd.points = pcd.converted.size();
  }
  return pcd;
}

}  // namespace raves
