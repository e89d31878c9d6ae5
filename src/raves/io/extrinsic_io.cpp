#include "raves/io/extrinsic_io.hpp"

#include "raves/core/error.hpp"
#include "raves/io/calib_text.hpp"
#include "raves/io/extrinsic_document.hpp"
#include "raves/io/file_bytes.hpp"
#include "raves/io/json_yaml.hpp"

namespace raves {

namespace {

/// KITTI: Tr_velo_to_cam maps into camera 0, R0_rect rectifies, and P2's fourth column holds K * b, the
/// offset of camera 2 from camera 0 in the rectified frame.
Eigen::Isometry3d kittiExtrinsic(const io_detail::CalibText& calib, const std::string& src) {
  const Eigen::MatrixXd P2 = io_detail::calibMatrix(calib, "P2", 3, 4, src);
  const std::string tr_key = calib.count("Tr_velo_to_cam") ? "Tr_velo_to_cam" : "Tr";
  Eigen::Matrix4d Tr = Eigen::Matrix4d::Identity();
  Tr.topRows<3>() = io_detail::calibMatrix(calib, tr_key, 3, 4, src);
  Eigen::Matrix4d R0 = Eigen::Matrix4d::Identity();  // the odometry benchmark's calib has no R0_rect
  if (calib.count("R0_rect")) R0.topLeftCorner<3, 3>() = io_detail::calibMatrix(calib, "R0_rect", 3, 3, src);
  const Eigen::Matrix3d K = P2.leftCols<3>();
  if (std::abs(K.determinant()) < 1e-12) throw InputError(src, "P2's 3x3 block is singular");
  Eigen::Matrix4d B = Eigen::Matrix4d::Identity();
  B.topRightCorner<3, 1>() = K.inverse() * P2.col(3);
  return io_detail::rigidFromMatrix(B * R0 * Tr, src);
}

}  // namespace

Eigen::Isometry3d readExtrinsic(const std::filesystem::path& path) {
  const std::string src = path.string();
  const std::string text = io_detail::readFileBytes(path);
  if (!io_detail::looksLikeJson(text)) {
    const auto calib = io_detail::parseCalibText(text);
    if (io_detail::isKittiCalib(calib)) return kittiExtrinsic(calib, src);
    if (io_detail::isOpenCalibText(calib)) return io_detail::rigidFromMatrix(io_detail::calibMatrix(calib, "T", 3, 4, src), src);
  }
  return io_detail::extrinsicFromDocument(io_detail::parseJsonOrYaml(text, src), src);
}

void writeExtrinsicJson(const std::filesystem::path& path, const Eigen::Isometry3d& T_camera_lidar) {
  nlohmann::json rows = nlohmann::json::array();
  const Eigen::Matrix4d M = T_camera_lidar.matrix();
  for (int r = 0; r < 4; ++r) rows.push_back({M(r, 0), M(r, 1), M(r, 2), M(r, 3)});
  io_detail::writeFileBytes(path, nlohmann::json{{"T_camera_lidar", rows}}.dump(2) + "\n");
}

}  // namespace raves
