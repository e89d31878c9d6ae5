// calibration.json / calibration.yaml: one document built once, dumped as JSON or emitted as YAML.
#include "raves/io/calibration_io.hpp"

#include <cstdio>
#include <limits>
#include <type_traits>

#include "raves/core/error.hpp"
#include "raves/io/extrinsic_document.hpp"
#include "raves/io/file_bytes.hpp"
#include "raves/io/json_yaml.hpp"

namespace raves {

namespace {

using ojson = nlohmann::ordered_json;

ojson rows(const Eigen::MatrixXd& M) {
  ojson out = ojson::array();
  for (int r = 0; r < M.rows(); ++r) {
    ojson row = ojson::array();
    for (int c = 0; c < M.cols(); ++c) row.push_back(M(r, c));
    out.push_back(row);
  }
  return out;
}

ojson vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::string fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

/// tf2's static_transform_publisher arguments for the pose of `child` in `parent`: x y z qx qy qz qw parent child.
std::string rosArguments(const Eigen::Isometry3d& T_parent_child, const std::string& parent, const std::string& child) {
  const Eigen::Vector3d t = T_parent_child.translation();
  const Eigen::Vector4d q = quaternionXYZW(T_parent_child.linear());
  std::string s;
  for (double v : {t.x(), t.y(), t.z(), q[0], q[1], q[2], q[3]}) s += fmt(v) + " ";
  return s + parent + " " + child;
}

ojson pose(const Eigen::Isometry3d& T) {
  return {{"translation", vec(T.translation())},
          {"quaternion_xyzw", vec(quaternionXYZW(T.linear()))},
          {"roll_pitch_yaw_deg", vec(rollPitchYaw(T.linear()) * kRadToDeg)}};
}

ojson document(const CalibrationResult& r) {
  const Eigen::Isometry3d& T = r.T_camera_lidar;
  const Eigen::Isometry3d Tinv = T.inverse();
  const Eigen::Vector4d q = quaternionXYZW(T.linear());
  ojson j;
  j["status"] = r.ok ? "ok" : "failed";
  if (!r.ok) j["failure_reason"] = r.failure_reason;
  j["T_camera_lidar"] = rows(T.matrix());
  j["T_lidar_camera"] = rows(Tinv.matrix());
  j["translation"] = vec(T.translation());
  j["quaternion"] = {{"x", q[0]}, {"y", q[1]}, {"z", q[2]}, {"w", q[3]}};
  j["lidar_in_camera"] = pose(T);
  j["camera_in_lidar"] = pose(Tinv);
  j["ros_static_transform"] = {{"camera_to_lidar", rosArguments(T, "camera", "lidar")},
                               {"lidar_to_camera", rosArguments(Tinv, "lidar", "camera")}};
  if (const auto sd = r.standardDeviations())
    j["uncertainty"] = {{"std_rotation_deg", vec(sd->head<3>())},
                        {"std_translation_m", vec(sd->tail<3>())},
                        {"covariance", rows(*r.covariance)}};
  j["warnings"] = r.warnings;
  j["feature_counts"] = r.feature_counts;
  j["stage_seconds"] = r.stage_seconds;
  j["statistics"] = r.statistics;
  return j;
}

template <typename Map>
void readMap(const nlohmann::json& j, const char* key, Map& out, const std::string& src) {
  if (!j.contains(key)) return;
  if (!j[key].is_object()) throw InputError(src, std::string("'") + key + "' must be a mapping");
  using Value = typename Map::mapped_type;
  for (const auto& [name, value] : j[key].items()) {
    if (value.is_null()) out[name] = std::numeric_limits<Value>::quiet_NaN();  // JSON writes NaN as null
    else if (std::is_integral_v<Value> && value.is_number_integer() && value.template get<std::int64_t>() >= 0 &&
             value.template get<std::int64_t>() <= std::numeric_limits<int>::max())
      out[name] = Value(value.template get<std::int64_t>());
    else if (!std::is_integral_v<Value> && value.is_number()) out[name] = value.template get<Value>();
    else throw InputError(src, std::string("'") + key + "." + name + "' must be a " + (std::is_integral_v<Value> ? "count" : "number"));
  }
}

}  // namespace

void writeCalibrationJson(const std::filesystem::path& path, const CalibrationResult& result) {
  io_detail::writeFileBytes(path, document(result).dump(2) + "\n");
}

void writeCalibrationYaml(const std::filesystem::path& path, const CalibrationResult& result) {
  io_detail::writeFileBytes(path, io_detail::toYaml(document(result)));
}

CalibrationResult readCalibration(const std::filesystem::path& path) {
  const std::string src = path.string();
  const nlohmann::json j = io_detail::parseJsonOrYaml(io_detail::readFileBytes(path), src);
  CalibrationResult r;
  r.T_camera_lidar = io_detail::extrinsicFromDocument(j, src);
  if (!j.contains("status") || !j["status"].is_string()) throw InputError(src, "no 'status' (not a calibration file)");
  const std::string status = j["status"];
  if (status != "ok" && status != "failed") throw InputError(src, "status must be 'ok' or 'failed'");
  r.ok = status == "ok";
  if (j.contains("failure_reason") && j["failure_reason"].is_string()) r.failure_reason = j["failure_reason"];
  if (j.contains("uncertainty") && j["uncertainty"].contains("covariance")) {
    const auto& c = j["uncertainty"]["covariance"];
    Matrix6d cov;
    if (!c.is_array() || c.size() != 6) throw InputError(src, "covariance must be 6x6");
    for (int a = 0; a < 6; ++a) {
      if (!c[a].is_array() || c[a].size() != 6) throw InputError(src, "covariance must be 6x6");
      for (int b = 0; b < 6; ++b) {
        if (!c[a][b].is_number()) throw InputError(src, "covariance must hold numbers");
        cov(a, b) = c[a][b].get<double>();
      }
    }
    r.covariance = cov;
  }
  if (j.contains("warnings")) {
    if (!j["warnings"].is_array()) throw InputError(src, "'warnings' must be a list");
    for (const auto& w : j["warnings"]) {
      if (!w.is_string()) throw InputError(src, "'warnings' must hold strings");
      r.warnings.push_back(w);
    }
  }
  readMap(j, "feature_counts", r.feature_counts, src);
  readMap(j, "stage_seconds", r.stage_seconds, src);
  readMap(j, "statistics", r.statistics, src);
  return r;
}

}  // namespace raves
