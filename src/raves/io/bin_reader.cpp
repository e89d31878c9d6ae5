// Raw float32 records: KITTI's x y z intensity, nuScenes' x y z intensity ring, or a user's field list.
#include <cstring>

#include "raves/core/error.hpp"
#include "raves/io/cloud_assembler.hpp"
#include "raves/io/cloud_readers.hpp"
#include "raves/io/file_bytes.hpp"
#include "raves/io/text_tokens.hpp"

namespace raves {

std::vector<std::string> parseBinFields(const std::string& spec) {
  std::vector<std::string> fields;
  std::vector<std::string> pieces;
  std::size_t start = 0;
  for (std::size_t comma; (comma = spec.find(',', start)) != std::string::npos; start = comma + 1)
    pieces.push_back(spec.substr(start, comma - start));
  pieces.push_back(spec.substr(start));
  std::array<bool, io_detail::kRoleCount> seen{};
  for (const auto& piece : pieces) {
    const std::string name = io_detail::toLower(io_detail::trim(piece));
    if (name == "_") {
      fields.push_back(name);
      continue;
    }
    const auto role = io_detail::fieldRole(name);
    if (role == io_detail::FieldRole::None)
      throw InputError("--bin-fields", "unknown field '" + name + "' (use x, y, z, intensity, ring, time or _)");
    if (seen[int(role)]) throw InputError("--bin-fields", "field '" + name + "' is given twice");
    seen[int(role)] = true;
    fields.push_back(name);
  }
  if (!seen[0] || !seen[1] || !seen[2]) throw InputError("--bin-fields", "'" + spec + "' lacks x, y or z");
  return fields;
}

namespace io_detail {

PointCloud readBin(const std::filesystem::path& path, const std::vector<std::string>& given,
                   CloudReadReport* report) {
  const std::string src = path.string();
  // nuScenes names its sweeps *.pcd.bin; their records carry a fifth float, the ring.
  const bool nuscenes = given.empty() && path.filename().string().ends_with(".pcd.bin");
  const std::vector<std::string> fields =
      !given.empty() ? given
      : nuscenes     ? std::vector<std::string>{"x", "y", "z", "intensity", "ring"}
                     : std::vector<std::string>{"x", "y", "z", "intensity"};
  const std::string format = !given.empty() ? "raw float32 bin" : nuscenes ? "nuscenes bin" : "kitti bin";
  const std::string bytes = readFileBytes(path);
  const std::size_t record = fields.size() * sizeof(float);
  if (bytes.size() % record != 0)
    throw InputError(src, "size " + std::to_string(bytes.size()) + " bytes is not a multiple of the " +
                              std::to_string(record) + "-byte record (" + format + ": " +
                              std::to_string(fields.size()) + " float32 per point); check --bin-fields");
  const std::vector<FieldRole> roles = assignRoles(fields);
  CloudAssembler cloud(src, roles, false);
  const std::size_t n = bytes.size() / record;
  cloud.reserve(n, n);
  std::array<double, kRoleCount> v{};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (roles[f] == FieldRole::None) continue;
      float value;
      std::memcpy(&value, bytes.data() + i * record + f * sizeof(float), sizeof value);
      v[int(roles[f])] = value;
    }
    cloud.add(v);
  }
  return cloud.finish(format, fields, report);
}

}  // namespace io_detail
}  // namespace raves
