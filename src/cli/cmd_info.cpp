// raves-calib info FILE...: what each input file holds, so a user can check a dataset before calibrating.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "raves/bag/bag_messages.hpp"
#include "raves/bag/bag_reader.hpp"
#include "raves/core/error.hpp"
#include "raves/core/transform.hpp"
#include "raves/features/sensor_origin.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"

namespace raves::cli {

namespace {

struct InfoOptions {
  std::vector<std::string> files;
  std::string bin_fields;
  std::string image_size;  ///< "WxH", for camera files without a size (KITTI, OpenCalib)
};

std::string fmt(const char* format, auto... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// Horizontal field of view: 360 degrees minus the widest azimuth gap without points (0.1-degree bins).
double azimuthCoverageDeg(const std::vector<double>& azimuth_deg) {
  constexpr int kBins = 3600;
  std::vector<bool> occupied(kBins, false);
  for (double a : azimuth_deg) occupied[std::clamp(int((a + 180.0) * 10.0), 0, kBins - 1)] = true;
  if (std::none_of(occupied.begin(), occupied.end(), [](bool b) { return b; })) return 0.0;
  int widest = 0, run = 0;
  for (int i = 0; i < 2 * kBins; ++i) {  // twice round, so a gap across +-180 counts whole
    run = occupied[i % kBins] ? 0 : run + 1;
    widest = std::max(widest, std::min(run, kBins));
  }
  return 360.0 - widest / 10.0;
}

void printCloud(const std::string& path, const InfoOptions& options) {
  CloudReadOptions read_options;
  if (!options.bin_fields.empty()) read_options.bin_fields = parseBinFields(options.bin_fields);
  CloudReadReport report;
  const PointCloud cloud = readPointCloud(path, read_options, &report);
  std::string fields;
  for (const auto& f : report.fields) fields += (fields.empty() ? "" : " ") + f;
  std::cout << path << "\n  format: " << report.format << "\n  points: " << cloud.size() << " (of "
            << report.points_in_file << " in the file; " << report.dropped_non_finite << " non-finite dropped)\n"
            << "  fields: " << fields << "\n  channels: intensity " << (cloud.hasIntensity() ? "yes" : "no")
            << ", ring " << (cloud.hasRing() ? "yes" : "no") << ", time " << (cloud.hasTime() ? "yes" : "no") << "\n";
  if (cloud.empty()) return;
  const auto [lo, hi] = bounds(cloud);
  std::cout << fmt("  bounds: x [%.3f, %.3f]  y [%.3f, %.3f]  z [%.3f, %.3f] m\n", lo.x(), hi.x(), lo.y(), hi.y(),
                   lo.z(), hi.z());
  std::vector<float> range;
  std::vector<double> azimuth, elevation;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : cloud.points) {
    range.push_back(p.norm());
    centroid += p.cast<double>();
    if (p.norm() < 1e-6f) continue;  // no direction
    azimuth.push_back(std::atan2(double(p.y()), double(p.x())) * kRadToDeg);
    elevation.push_back(std::atan2(double(p.z()), std::hypot(double(p.x()), double(p.y()))) * kRadToDeg);
  }
  centroid /= double(cloud.size());
  const float range_min = *std::min_element(range.begin(), range.end());
  const float range_max = *std::max_element(range.begin(), range.end());
  std::nth_element(range.begin(), range.begin() + range.size() / 2, range.end());
  std::cout << fmt("  range: min %.3f  median %.3f  max %.3f m\n", range_min, range[range.size() / 2], range_max);
  if (!elevation.empty()) {
    const auto [el_lo, el_hi] = std::minmax_element(elevation.begin(), elevation.end());
    std::cout << fmt("  field of view (from the origin): azimuth %.1f deg, elevation [%.1f, %.1f] deg\n",
                     azimuthCoverageDeg(azimuth), *el_lo, *el_hi);
  }
  std::cout << fmt("  centroid: %.3f m from the origin\n", centroid.norm());
  if (const auto lidar = offsetSpinningOrigin(cloud))
    std::cout << fmt("  spinning LiDAR at [%.2f %.2f %.2f] m, not at the origin (a vehicle frame?): calibrate looks "
                     "from there\n",
                     lidar->x(), lidar->y(), lidar->z());
  if (cloud.hasIntensity()) {
    const auto [i_lo, i_hi] = std::minmax_element(cloud.intensity.begin(), cloud.intensity.end());
    const char* hint = *i_hi <= 0.f   ? "all zero: no usable intensity"
                       : *i_hi <= 1.f ? "looks normalised to 0..1"
                       : *i_hi <= 255.f ? "looks like 0..255"
                                        : "raw sensor units (above 255)";
    std::cout << fmt("  intensity: [%.4g, %.4g] (%s)\n", *i_lo, *i_hi, hint);
  }
  if (cloud.hasTime()) {
    const auto [t_lo, t_hi] = std::minmax_element(cloud.time.begin(), cloud.time.end());
    std::cout << fmt("  time: [%.6f, %.6f] s (span %.6f s)\n", *t_lo, *t_hi, *t_hi - *t_lo);
  }
}

void printImage(const std::string& path) {
  const ImageU8 image = readImage(path);  // validates, and is what the pipeline will see
  const cv::Mat original = cv::imread(path, cv::IMREAD_UNCHANGED);
  const int bits = original.depth() == CV_16U ? 16 : 8;
  std::cout << path << "\n  image: " << image.width << "x" << image.height << ", " << original.channels()
            << " channel(s), " << bits << "-bit" << (bits == 16 ? " (scaled to 8-bit on reading)" : "") << "\n";
}

std::string join(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += fmt("%s%.9g", s.empty() ? "" : " ", x);
  return s.empty() ? "none" : s;
}

void printCamera(const CameraModel& camera) {
  std::cout << "  camera: " << camera.name() << ", " << camera.width() << "x" << camera.height() << "\n";
  auto intrinsics = [](const Eigen::Matrix3d& K, const std::vector<double>& D, const char* model) {
    std::cout << fmt("    fx %.6g  fy %.6g  cx %.6g  cy %.6g\n", K(0, 0), K(1, 1), K(0, 2), K(1, 2))
              << "    distortion (" << model << "): " << join(D) << "\n";
  };
  if (const auto* p = dynamic_cast<const PinholeCamera*>(&camera)) intrinsics(p->K(), p->distortion(), "k1 k2 p1 p2 [k3 [k4 k5 k6]]");
  if (const auto* f = dynamic_cast<const FisheyeCamera*>(&camera)) intrinsics(f->K(), f->distortion(), "equidistant k1..k4");
}

void printTransform(const Eigen::Isometry3d& T) {
  const Eigen::Matrix4d M = T.matrix();
  std::cout << "  T_camera_lidar (p_camera = T * p_lidar):\n";
  for (int r = 0; r < 4; ++r) std::cout << fmt("    %12.8f %12.8f %12.8f %12.8f\n", M(r, 0), M(r, 1), M(r, 2), M(r, 3));
  const Eigen::Vector4d q = quaternionXYZW(T.linear());
  const Eigen::Vector3d rpy = rollPitchYaw(T.linear()) * kRadToDeg;
  const Eigen::Vector3d lidar_in_camera = T.translation(), camera_in_lidar = T.inverse().translation();
  std::cout << fmt("    translation %.6f %.6f %.6f m; quaternion xyzw %.8f %.8f %.8f %.8f\n", lidar_in_camera.x(),
                   lidar_in_camera.y(), lidar_in_camera.z(), q[0], q[1], q[2], q[3])
            << fmt("    roll pitch yaw %.4f %.4f %.4f deg; rotation angle %.4f deg\n", rpy.x(), rpy.y(), rpy.z(),
                   rotationAngleDeg(T.linear()))
            << fmt("    camera position in the LiDAR frame: %.6f %.6f %.6f m\n", camera_in_lidar.x(), camera_in_lidar.y(),
                   camera_in_lidar.z());
}

std::optional<ImageSize> parseImageSize(const std::string& spec) {
  if (spec.empty()) return std::nullopt;
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(spec.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w <= 0 || h <= 0)
    throw InputError("--image-size", "'" + spec + "' is not WIDTHxHEIGHT");
  return ImageSize{w, h};
}

/// Camera and extrinsic files share extensions (and KITTI's calib holds both), so each reader is tried.
void printCalibrationFile(const std::string& path, const InfoOptions& options) {
  std::unique_ptr<CameraModel> camera;
  std::optional<Eigen::Isometry3d> extrinsic;
  const auto size = parseImageSize(options.image_size);
  std::string camera_error, extrinsic_error;
  // The reason alone: the message names the file once, in front.
  auto reason = [&](const InputError& e) { return std::string(e.what()).substr(std::min(path.size() + 2, std::string(e.what()).size())); };
  try {
    camera = readCamera(path, size);
  } catch (const InputError& e) {
    camera_error = reason(e);
  }
  try {
    extrinsic = readExtrinsic(path);
  } catch (const InputError& e) {
    extrinsic_error = reason(e);
  }
  if (!camera && !extrinsic)
    throw InputError(path, "neither a camera nor an extrinsic file (as camera: " + camera_error +
                               "; as extrinsic: " + extrinsic_error + ")");
  std::cout << path << "\n";
  if (camera) printCamera(*camera);
  else if (camera_error.find("no image size") != std::string::npos)
    std::cout << "  camera intrinsics present but without an image size (give --image-size WxH to show them)\n";
  if (extrinsic) printTransform(*extrinsic);
}

/// Nanoseconds since the epoch as exact decimal seconds.
std::string epochSeconds(std::int64_t ns) {
  return fmt("%s%lld.%09lld", ns < 0 ? "-" : "", static_cast<long long>(std::llabs(ns) / 1000000000),
             static_cast<long long>(std::llabs(ns) % 1000000000));
}

/// A recording's topics with their types, counts, spans and rates.
void printBag(const std::string& path) {
  const auto bag = openBag(path);
  std::uint64_t messages = 0;
  for (const auto& t : bag->topics()) messages += t.count;
  std::cout << path << "\n  format: " << bag->format() << "\n"
            << fmt("  duration: %.3f s (from %s to %s s since the epoch), %llu messages, %zu topics\n",
                   double(bag->endNs() - bag->startNs()) * 1e-9, epochSeconds(bag->startNs()).c_str(),
                   epochSeconds(bag->endNs()).c_str(), static_cast<unsigned long long>(messages), bag->topics().size());
  for (const auto& t : bag->topics()) {
    const double span = double(t.last_ns - t.first_ns) * 1e-9;
    const std::string rate = t.count > 1 && span > 0 ? fmt(", %.2f Hz", double(t.count - 1) / span) : "";
    std::cout << "  " << t.name << "\n    " << t.type << " (" << kindName(messageKind(t.type)) << ")"
              << fmt(": %llu messages over %.3f s", static_cast<unsigned long long>(t.count), span) << rate
              << fmt(", from +%.3f s\n", double(t.first_ns - bag->startNs()) * 1e-9);
  }
}

void runInfo(const InfoOptions& options) {
  for (const auto& path : options.files) {
    const std::string ext = lowerExtension(path);
    if (looksLikeBag(path)) printBag(path);
    else if (ext == ".pcd" || ext == ".ply" || ext == ".bin") printCloud(path, options);
    else if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff")
      printImage(path);
    else printCalibrationFile(path, options);
  }
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  auto* cmd = app.add_subcommand("info", "Describe point clouds, images, camera and extrinsic files, and recordings");
  cmd->add_option("files", options->files, "Files to describe (.pcd .ply .bin, images, camera / extrinsic files, .bag .mcap .db3 or a ROS 2 bag directory)")
      ->required();
  cmd->add_option("--bin-fields", options->bin_fields,
                  "Float32 fields of a raw .bin, e.g. x,y,z,intensity,ring (_ skips one); default KITTI x,y,z,intensity");
  cmd->add_option("--image-size", options->image_size, "WIDTHxHEIGHT for camera files that lack it (KITTI calib)");
  cmd->callback([options] { runInfo(*options); });
}

}  // namespace raves::cli
