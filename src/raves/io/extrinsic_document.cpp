#include "raves/io/extrinsic_document.hpp"

#include "raves/core/error.hpp"
#include "raves/core/transform.hpp"

namespace raves::io_detail {

namespace {

std::vector<double> flatNumbers(const nlohmann::json& j, const std::string& src, const std::string& key) {
  std::vector<double> out;
  const auto collect = [&](const auto& self, const nlohmann::json& v, int depth) -> void {
    if (v.is_array() && depth < 2) {
      for (const auto& e : v) self(self, e, depth + 1);
    } else if (v.is_number()) {
      out.push_back(v.get<double>());
    } else {
      throw InputError(src, "'" + key + "' must be a matrix of numbers");
    }
  };
  collect(collect, j, 0);
  return out;
}

Eigen::MatrixXd matrixEntry(const nlohmann::json& j, const std::string& src, const std::string& key) {
  const auto v = flatNumbers(j, src, key);
  if (v.size() != 16 && v.size() != 12)
    throw InputError(src, "'" + key + "' must be 4x4 (or 3x4), has " + std::to_string(v.size()) + " values");
  Eigen::MatrixXd M(int(v.size()) / 4, 4);
  for (int r = 0; r < M.rows(); ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = v[std::size_t(r * 4 + c)];
  return M;
}

double number(const nlohmann::json& j, const char* key, const std::string& src) {
  if (!j.contains(key) || !j[key].is_number()) throw InputError(src, std::string("quaternion needs a number '") + key + "'");
  return j[key].get<double>();
}

}  // namespace

Eigen::Isometry3d rigidFromMatrix(const Eigen::MatrixXd& M, const std::string& src) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topRows(M.rows()) = M;
  if (!T.allFinite()) throw InputError(src, "the transform has non-finite values");
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-6) throw InputError(src, "the last row is not 0 0 0 1");
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  // Files print 6 to 10 digits, so the rotation is orthonormal only to that precision.
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3 || R.determinant() <= 0)
    throw InputError(src, "the 3x3 block is not a rotation");
  return fromMatrix(T);
}

Eigen::Isometry3d extrinsicFromDocument(const nlohmann::json& j, const std::string& src) {
  if (!j.is_object()) throw InputError(src, "not an extrinsic file (expected a mapping)");
  if (j.contains("T_camera_lidar")) return rigidFromMatrix(matrixEntry(j["T_camera_lidar"], src, "T_camera_lidar"), src);
  if (j.contains("translation") && j.contains("quaternion")) {
    const auto t = flatNumbers(j["translation"], src, "translation");
    if (t.size() != 3) throw InputError(src, "'translation' must have 3 values");
    const auto& q = j["quaternion"];
    if (!q.is_object()) throw InputError(src, "'quaternion' must be {x, y, z, w}");
    const Eigen::Quaterniond quat(number(q, "w", src), number(q, "x", src), number(q, "y", src), number(q, "z", src));
    if (!std::isfinite(quat.norm()) || std::abs(quat.norm() - 1.0) > 1e-3)
      throw InputError(src, "the quaternion is not of unit length");
    if (!std::isfinite(t[0] + t[1] + t[2])) throw InputError(src, "the translation has non-finite values");
    return fromTranslationQuaternion(Eigen::Vector3d(t[0], t[1], t[2]), quat.normalized());
  }
  if (j.contains("T_lidar_camera"))
    return rigidFromMatrix(matrixEntry(j["T_lidar_camera"], src, "T_lidar_camera"), src).inverse();
  throw InputError(src, "no T_camera_lidar, translation + quaternion or T_lidar_camera");
}

}  // namespace raves::io_detail
