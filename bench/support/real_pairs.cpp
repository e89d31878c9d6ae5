#include "real_pairs.hpp"

#include <fstream>

#include "raves/core/transform.hpp"

namespace raves::bench {

namespace {

Eigen::Isometry3d transformFromJson(const nlohmann::json& rows) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = rows[r][c];
  return fromMatrix(M);
}

}  // namespace

std::vector<RealPair> realPairs(const std::filesystem::path& data) {
  std::ifstream in(data / "cases.json");
  if (!in) return {};
  const nlohmann::json all = nlohmann::json::parse(in);
  std::vector<RealPair> pairs;
  for (const auto& entry : all["cases"]) {
    if (entry.value("cropped_with_ground_truth", false)) continue;
    pairs.push_back({entry["id"], data / entry["lidar"].get<std::string>(), data / entry["image"].get<std::string>(),
                     entry.value("lidar_format", ""), entry["camera"], transformFromJson(entry["T_camera_lidar"]), entry});
  }
  return pairs;
}

}  // namespace raves::bench
