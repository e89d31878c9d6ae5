// Camera intrinsics files: detection by content, one parser per form, one constructor for all of them.
#include "raves/io/camera_io.hpp"

#include <yaml-cpp/yaml.h>

#include <opencv2/core.hpp>

#include "raves/core/error.hpp"
#include "raves/io/calib_text.hpp"
#include "raves/io/file_bytes.hpp"
#include "raves/io/json_yaml.hpp"
#include "raves/io/text_tokens.hpp"

namespace raves {

namespace {

/// What every form provides, before it becomes a camera model.
struct Intrinsics {
  std::string model;             ///< pinhole, fisheye, equirectangular (empty: from the distortion model)
  std::string distortion_model;  ///< plumb_bob, rational_polynomial, radtan, equidistant, none ...
  std::optional<ImageSize> size;
  Eigen::Matrix3d K = Eigen::Matrix3d::Zero();
  std::vector<double> D;
};

ImageSize resolveSize(const std::string& src, std::optional<ImageSize> in_file, std::optional<ImageSize> given) {
  if (in_file && (in_file->width <= 0 || in_file->height <= 0)) in_file.reset();  // ROS writes 0 for unknown
  if (in_file && given && (in_file->width != given->width || in_file->height != given->height))
    throw InputError(src, "the intrinsics are for a " + std::to_string(in_file->width) + "x" +
                              std::to_string(in_file->height) + " image, not " + std::to_string(given->width) +
                              "x" + std::to_string(given->height));
  const auto size = in_file ? in_file : given;
  if (!size) throw InputError(src, "the file gives no image size; supply it (e.g. from the image)");
  if (size->width <= 0 || size->height <= 0 || size->width > 100000 || size->height > 100000)
    throw InputError(src, "implausible image size " + std::to_string(size->width) + "x" + std::to_string(size->height));
  return *size;
}

/// Drops trailing zero coefficients beyond `max` (ROS pads, OpenCV's 12/14-term forms zero-fill).
std::vector<double> fitCoefficients(const std::string& src, std::vector<double> D, std::size_t max,
                                    const std::string& model) {
  while (D.size() > max && D.back() == 0.0) D.pop_back();
  if (D.size() > max)
    throw InputError(src, model + " distortion takes at most " + std::to_string(max) + " coefficients, got " +
                              std::to_string(D.size()));
  for (double d : D)
    if (!std::isfinite(d)) throw InputError(src, "non-finite distortion coefficient");
  return D;
}

std::unique_ptr<CameraModel> makeCamera(const std::string& src, Intrinsics in, std::optional<ImageSize> given) {
  const ImageSize size = resolveSize(src, in.size, given);
  const std::string model = io_detail::toLower(in.model);
  const std::string dist = io_detail::toLower(in.distortion_model);
  if (model == "equirectangular" || dist == "equirectangular")
    return std::make_unique<EquirectangularCamera>(size.width, size.height);
  const double fx = in.K(0, 0), fy = in.K(1, 1), cx = in.K(0, 2), cy = in.K(1, 2);
  if (!in.K.allFinite() || !(fx > 0) || !(fy > 0))
    throw InputError(src, "the camera matrix needs positive, finite focal lengths");
  const bool fisheye_dist = dist == "equidistant" || dist == "fisheye" || dist == "kannala_brandt";
  if (model == "fisheye" || (model.empty() && fisheye_dist)) {
    if (!fisheye_dist && !dist.empty() && dist != "none")
      throw InputError(src, "fisheye camera with distortion model '" + in.distortion_model + "'");
    return std::make_unique<FisheyeCamera>(size.width, size.height, fx, fy, cx, cy,
                                           fitCoefficients(src, in.D, 4, "equidistant"));
  }
  if (model != "pinhole" && !model.empty()) throw InputError(src, "unknown camera model '" + in.model + "'");
  if (fisheye_dist) throw InputError(src, "pinhole camera with distortion model '" + in.distortion_model + "'");
  if (dist != "plumb_bob" && dist != "rational_polynomial" && dist != "radtan" && dist != "none" && !dist.empty())
    throw InputError(src, "unknown distortion model '" + in.distortion_model +
                              "' (plumb_bob, rational_polynomial, radtan, equidistant or none)");
  std::vector<double> D = fitCoefficients(src, in.D, 8, "radial-tangential");
  if (!D.empty() && D.size() != 4 && D.size() != 5 && D.size() != 8) D.resize(D.size() < 5 ? 5 : 8, 0.0);
  return std::make_unique<PinholeCamera>(size.width, size.height, fx, fy, cx, cy, std::move(D));
}

// ---- JSON and ROS camera_info YAML (one document model) ----

std::vector<double> numbers(const nlohmann::json& j, const std::string& src, const std::string& what) {
  std::vector<double> out;
  const auto collect = [&](const auto& self, const nlohmann::json& v) -> void {
    if (v.is_array()) {
      for (const auto& e : v) self(self, e);
    } else if (v.is_number()) {
      out.push_back(v.get<double>());
    } else {
      throw InputError(src, "'" + what + "' must hold numbers");
    }
  };
  // ROS and OpenCV-style matrices nest their values under "data".
  collect(collect, j.is_object() && j.contains("data") ? j["data"] : j);
  return out;
}

Eigen::Matrix3d matrix3(const nlohmann::json& j, const std::string& src, const std::string& what) {
  const auto v = numbers(j, src, what);
  if (v.size() != 9) throw InputError(src, "'" + what + "' must have 9 values, has " + std::to_string(v.size()));
  Eigen::Matrix3d K;
  for (int i = 0; i < 9; ++i) K(i / 3, i % 3) = v[std::size_t(i)];
  return K;
}

std::optional<ImageSize> sizeFrom(const nlohmann::json& j, const char* w, const char* h, const std::string& src) {
  if (!j.contains(w) && !j.contains(h)) return std::nullopt;
  if (!j.contains(w) || !j.contains(h) || !j[w].is_number_integer() || !j[h].is_number_integer())
    throw InputError(src, std::string("'") + w + "' and '" + h + "' must both be integers");
  const auto width = j[w].get<std::int64_t>(), height = j[h].get<std::int64_t>();
  if (width < 0 || height < 0 || width > 100000 || height > 100000) throw InputError(src, "implausible image size");
  return ImageSize{int(width), int(height)};
}

std::string stringOr(const nlohmann::json& j, const char* key, const std::string& src) {
  if (!j.contains(key)) return "";
  if (!j[key].is_string()) throw InputError(src, std::string("'") + key + "' must be a string");
  return j[key].get<std::string>();
}

Intrinsics fromDocument(const nlohmann::json& j, const std::string& src) {
  if (!j.is_object()) throw InputError(src, "not a camera file (expected a mapping)");
  Intrinsics in;
  if (j.contains("camera_matrix")) {  // ROS camera_info
    in.size = sizeFrom(j, "image_width", "image_height", src);
    in.K = matrix3(j["camera_matrix"], src, "camera_matrix");
    in.distortion_model = stringOr(j, "distortion_model", src);
    if (in.distortion_model.empty()) throw InputError(src, "camera_info has no distortion_model");
    if (j.contains("distortion_coefficients")) in.D = numbers(j["distortion_coefficients"], src, "distortion_coefficients");
  } else if (j.contains("K")) {  // the plain JSON form
    in.model = stringOr(j, "model", src);
    in.size = sizeFrom(j, "width", "height", src);
    in.K = matrix3(j["K"], src, "K");
    in.distortion_model = stringOr(j, "distortion_model", src);
    if (j.contains("D")) in.D = numbers(j["D"], src, "D");
  } else if (stringOr(j, "model", src) == "equirectangular") {
    in.model = "equirectangular";
    in.size = sizeFrom(j, "width", "height", src);
  } else {
    throw InputError(src, "not a camera file (no camera_matrix or K)");
  }
  return in;
}

// ---- OpenCV FileStorage YAML (%YAML:1.0, !!opencv-matrix), which only OpenCV itself parses ----

/// OpenCV allocates rows x cols before it reads the data, so a corrupt size must be stopped first.
void checkOpenCvMatrixSizes(const std::string& text, const std::string& src) {
  for (const char* key : {"rows:", "cols:"})
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
      const std::string_view rest = io_detail::trim(std::string_view(text).substr(at + 5, 32));
      const auto digits = rest.substr(0, std::min(rest.find_first_not_of("0123456789"), rest.size()));
      if (!io_detail::parseUnsigned(digits, 64)) throw InputError(src, "implausible OpenCV matrix size");
    }
}

Intrinsics fromOpenCvStorage(const std::string& text, const std::string& src) {
  checkOpenCvMatrixSizes(text, src);
  Intrinsics in;
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs.isOpened()) throw InputError(src, "cannot parse as OpenCV FileStorage");
    auto node = [&](std::initializer_list<const char*> names) {
      for (const char* n : names)
        if (!fs[n].empty()) return fs[n];
      return cv::FileNode();
    };
    auto matrix = [&](const cv::FileNode& n, const char* what) {
      cv::Mat m;
      if (n.isMap()) n >> m;
      else if (n.isSeq()) for (const auto& e : n) m.push_back(e.real());
      else throw InputError(src, std::string("OpenCV file has no ") + what);
      m.convertTo(m, CV_64F);
      return std::vector<double>(m.begin<double>(), m.end<double>());
    };
    const auto K = matrix(node({"camera_matrix", "K", "cameraMatrix", "Camera_Matrix"}), "camera_matrix");
    if (K.size() != 9) throw InputError(src, "camera_matrix must be 3x3");
    for (int i = 0; i < 9; ++i) in.K(i / 3, i % 3) = K[std::size_t(i)];
    const auto D = node({"distortion_coefficients", "D", "dist_coeffs", "distCoeffs", "Distortion_Coefficients"});
    if (!D.empty()) in.D = matrix(D, "distortion_coefficients");
    const auto w = node({"image_width", "width"}), h = node({"image_height", "height"});
    if (!w.empty() && !h.empty() && w.isInt() && h.isInt()) in.size = ImageSize{int(w), int(h)};
    const auto model = node({"distortion_model", "model"});
    if (model.isString()) in.distortion_model = std::string(model);
  } catch (const cv::Exception& e) {
    throw InputError(src, "invalid OpenCV FileStorage: " + e.msg);
  }
  return in;
}

// ---- KITTI and OpenCalib calibration text: K without an image size ----

Intrinsics fromCalibText(const io_detail::CalibText& calib, const std::string& src) {
  Intrinsics in;
  in.distortion_model = "radtan";
  if (io_detail::isKittiCalib(calib)) {
    in.K = io_detail::calibMatrix(calib, "P2", 3, 4, src).leftCols<3>();  // rectified: no distortion
  } else {
    in.K = io_detail::calibMatrix(calib, "K", 3, 3, src);
    if (calib.count("D")) in.D = calib.at("D");
  }
  return in;
}

}  // namespace

std::unique_ptr<CameraModel> cameraFromIntrinsics(const std::string& source, ImageSize size, const double (&K)[9],
                                                  const std::string& distortion_model, const std::vector<double>& D) {
  Intrinsics in;
  in.distortion_model = distortion_model;
  in.size = size;
  in.K = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(K);
  in.D = D;
  return makeCamera(source, std::move(in), std::nullopt);
}

std::unique_ptr<CameraModel> readCamera(const std::filesystem::path& path, std::optional<ImageSize> image_size) {
  const std::string src = path.string();
  const std::string text = io_detail::readFileBytes(path);
  if (io_detail::startsWith(io_detail::trim(text), "%YAML") || text.find("!!opencv-matrix") != std::string::npos)
    return makeCamera(src, fromOpenCvStorage(text, src), image_size);
  if (!io_detail::looksLikeJson(text)) {
    const auto calib = io_detail::parseCalibText(text);
    if (io_detail::isKittiCalib(calib) || (calib.count("K") && calib.at("K").size() == 9))
      return makeCamera(src, fromCalibText(calib, src), image_size);
  }
  return makeCamera(src, fromDocument(io_detail::parseJsonOrYaml(text, src), src), image_size);
}

std::unique_ptr<CameraModel> cameraFromJsonText(const std::string& json_text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("invalid JSON: ") + e.what());
  }
  return makeCamera(source, fromDocument(j, source), std::nullopt);
}

void writeCameraInfoYaml(const std::filesystem::path& path, const CameraModel& camera) {
  nlohmann::ordered_json j;
  j["image_width"] = camera.width();
  j["image_height"] = camera.height();
  j["camera_name"] = "camera";
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  std::vector<double> D;
  std::string model = "equirectangular";  // not a ROS model; raves reads it back
  if (const auto* p = dynamic_cast<const PinholeCamera*>(&camera)) {
    K = p->K();
    D = p->distortion();
    model = D.size() > 5 ? "rational_polynomial" : "plumb_bob";
    if (D.size() <= 5) D.resize(5, 0.0);
  } else if (const auto* f = dynamic_cast<const FisheyeCamera*>(&camera)) {
    K = f->K();
    D = f->distortion();
    D.resize(4, 0.0);
    model = "equidistant";
  }
  auto rosMatrix = [](int rows, int cols, std::vector<double> data) {
    return nlohmann::ordered_json{{"rows", rows}, {"cols", cols}, {"data", data}};
  };
  j["camera_matrix"] = rosMatrix(3, 3, {K(0, 0), K(0, 1), K(0, 2), K(1, 0), K(1, 1), K(1, 2), K(2, 0), K(2, 1), K(2, 2)});
  j["distortion_model"] = model;
  j["distortion_coefficients"] = rosMatrix(1, int(D.size()), D);
  j["rectification_matrix"] = rosMatrix(3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  j["projection_matrix"] = rosMatrix(3, 4, {K(0, 0), 0, K(0, 2), 0, 0, K(1, 1), K(1, 2), 0, 0, 0, 1, 0});
  io_detail::writeFileBytes(path, io_detail::toYaml(j));
}

void checkImageMatchesCamera(const std::string& image_source, ImageSize image, const CameraModel& camera) {
  if (image.width != camera.width() || image.height != camera.height())
    throw InputError(image_source, "the image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                       " but the camera intrinsics are for " + std::to_string(camera.width()) + "x" +
                                       std::to_string(camera.height()));
}

}  // namespace raves
