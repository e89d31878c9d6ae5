#include "raves/sim/case_writer.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "raves/core/error.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"

namespace raves::sim {
namespace {

using nlohmann::json;

json matrix(const Eigen::Isometry3d& T) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({T.matrix()(r, 0), T.matrix()(r, 1), T.matrix()(r, 2), T.matrix()(r, 3)});
  return rows;
}
template <typename V>
json vec(const V& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) {
    const double x = double(v[i]);
    a.push_back(std::isfinite(x) ? json(x) : json(nullptr));
  }
  return a;
}

json cameraJson(const CameraModel& camera) {
  json j{{"model", camera.name()}, {"width", camera.width()}, {"height", camera.height()}};
  if (const auto* p = dynamic_cast<const PinholeCamera*>(&camera)) {
    const Eigen::Matrix3d K = p->K();
    j["K"] = {{K(0, 0), K(0, 1), K(0, 2)}, {K(1, 0), K(1, 1), K(1, 2)}, {K(2, 0), K(2, 1), K(2, 2)}};
    j["distortion_model"] = "radtan";
    j["D"] = p->distortion();
  } else if (const auto* f = dynamic_cast<const FisheyeCamera*>(&camera)) {
    const Eigen::Matrix3d K = f->K();
    j["K"] = {{K(0, 0), K(0, 1), K(0, 2)}, {K(1, 0), K(1, 1), K(1, 2)}, {K(2, 0), K(2, 1), K(2, 2)}};
    j["distortion_model"] = "equidistant";
    j["D"] = f->distortion();
    j["max_theta_deg"] = f->maxTheta() * 180.0 / 3.141592653589793;
  }
  return j;
}

json lidarJson(const LidarModel& m) {
  json j{{"model", lidarKindName(m.kind)},
         {"pattern", m.spinning ? "spinning" : "rosette"},
         {"beams", m.beams},
         {"points_per_second", m.points_per_second},
         {"min_range_m", m.min_range},
         {"max_range_m", m.max_range},
         {"range_noise_sigma_m", m.range_noise_m},
         {"beam_divergence_rad", m.beam_divergence_rad}};
  if (m.spinning) {
    j["elevations_deg"] = m.elevations_deg;
    j["columns_per_revolution"] = m.columns_per_revolution;
    j["rotation_hz"] = m.rotation_hz;
    j["azimuth_resolution_deg"] = 360.0 / m.columns_per_revolution;
    j["azimuth_window_deg"] = m.azimuth_window_deg ? json(*m.azimuth_window_deg) : json(nullptr);
  } else {
    j["field_of_view_deg"] = {2 * m.half_fov_horizontal_deg, 2 * m.half_fov_vertical_deg};
  }
  return j;
}

}  // namespace

std::string cloudFileName(const SimulatedCase& s, int frame) {
  if (s.clouds.size() == 1) return "cloud.pcd";
  char name[32];
  std::snprintf(name, sizeof name, "cloud_%03d.pcd", frame);
  return name;
}

std::string manifestJson(const SimulatedCase& s) {
  const SimulationOptions& o = s.options;
  json j;
  j["generator"] = "raves-calib simulate";
  j["seed"] = o.seed;
  j["scene"] = {{"kind", sceneKindName(o.scene)}, {"checkerboard", o.checkerboard}, {"primitives", s.primitive_count}};
  j["lidar"] = lidarJson(s.lidar);
  j["camera"] = cameraJson(*s.camera);
  j["noise"] = {{"camera_noise", o.camera_noise},   {"vignetting", o.vignetting},       {"lidar_range_noise", o.lidar_noise},
                {"mixed_points", o.mixed_points},   {"random_dropouts", o.random_dropouts}};
  j["T_camera_lidar"] = matrix(s.T_camera_lidar);
  j["mounting"] = {{"source", o.extrinsic ? "given" : o.random_extrinsic ? "random" : "default"},
                   {"overlap", s.overlap},
                   {"min_overlap", o.random_extrinsic ? json(o.min_overlap) : json(nullptr)},
                   {"attempts", s.mounting_attempts},
                   {"overlap_definition",
                    "fraction of the imaged pixels (those with a bearing under the lens model; a 64 x 48 grid) whose "
                    "direction, rotated into the LiDAR frame, lies inside the LiDAR's field of view (spinning: between "
                    "its lowest and highest beam and inside its azimuth window; rosette: inside its elliptic field of "
                    "view); translation ignored"}};
  const double T = s.trajectory.empty() ? 0.0 : s.trajectory.front().t_end - s.trajectory.front().t_start;
  j["sequence"] = {{"frames", s.clouds.size()},
                   {"motion", motionKindName(o.motion)},
                   {"image_frame", s.image_frame},
                   {"image_time_s", 0.0},
                   {"sweep_duration_s", T},
                   {"integration_s", s.lidar.spinning ? json(nullptr) : json(o.integration_s)}};
  json frames = json::array();
  for (std::size_t k = 0; k < s.trajectory.size(); ++k) {
    const SweepPose& p = s.trajectory[k];
    frames.push_back({{"frame", k},
                      {"cloud", cloudFileName(s, int(k))},
                      {"points", s.clouds[k].size()},
                      {"t_start_s", p.t_start},
                      {"t_end_s", p.t_end},
                      {"T_ref_lidar_start", matrix(p.T_ref_lidar_start)},
                      {"T_ref_lidar_end", matrix(p.T_ref_lidar_end)}});
  }
  j["trajectory"] = frames;
  j["T_world_lidar_at_image"] = matrix(s.T_world_lidar);
  json movers = json::array();
  for (const MoverInfo& m : s.movers)
    movers.push_back({{"kind", m.kind}, {"position_world_t0", vec(m.position)}, {"velocity_world", vec(m.velocity)}});
  j["movers"] = movers;
  if (s.checkerboard) {
    json lidar = json::array(), pixel = json::array(), world = json::array();
    for (std::size_t i = 0; i < s.board_corners_lidar.size(); ++i) {
      lidar.push_back(vec(s.board_corners_lidar[i]));
      pixel.push_back(vec(s.board_corners_pixel[i]));
      world.push_back(vec(s.checkerboard->corners_world[i]));
    }
    j["checkerboard"] = {{"inner_corners", {s.checkerboard->inner_cols, s.checkerboard->inner_rows}},
                         {"square_m", s.checkerboard->square},
                         {"size_m", {s.checkerboard->width, s.checkerboard->height}},
                         {"T_world_board", matrix(s.checkerboard->T_world_board)},
                         {"placement_rules_unmet", s.checkerboard->unmet_rules},
                         {"corners_lidar", lidar},
                         {"corners_pixel", pixel},
                         {"corners_world", world},
                         {"order", "row by row from the board's top-left as seen from its front, inner_corners[0] per row; "
                                   "corners_lidar in the reference LiDAR frame, corners_pixel null when not imaged; T_world_board: origin at "
                                   "the centre of the front face, x along the width, y up the board, z out of the face"}};
  }
  j["conventions"] = {
      {"frames", "LiDAR x forward, y left, z up; camera x right, y down, z forward; world z up, ground at z = 0"},
      {"T_camera_lidar", "maps LiDAR points into the camera frame, 4x4 row-major"},
      {"reference_frame", "the LiDAR's pose at the image exposure (time 0)"},
      {"point_time", "seconds since the start of the point's sweep; each point is in the LiDAR frame at its own time"},
      {"intensity", "0..100 diffuse reflectivity, 101..255 retro-reflectors, with range and incidence fall-off"},
      {"ring", "beam index by ascending elevation (rosette: laser index 0..5)"}};
  return j.dump(2) + "\n";
}

void writeSimulatedCase(const SimulatedCase& s, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot create the directory: " + ec.message());
  for (std::size_t k = 0; k < s.clouds.size(); ++k) writePcd(dir / cloudFileName(s, int(k)), s.clouds[k], PcdEncoding::Binary);
  writeImage(dir / "image.png", s.image);
  writeCameraInfoYaml(dir / "camera.yaml", *s.camera);
  writeExtrinsicJson(dir / "ground_truth.json", s.T_camera_lidar);
  std::ofstream manifest(dir / "manifest.json", std::ios::binary);
  manifest << manifestJson(s);
  if (!manifest) throw InputError((dir / "manifest.json").string(), "cannot write");
}

}  // namespace raves::sim
