#pragma once
// The LiDAR models' scan patterns and sensor characteristics. LiDAR frame: x forward, y left, z up.
// Spinning models rotate clockwise seen from above (as Velodyne and Ouster units do) and start each sweep
// facing backwards (-x), so the forward view, where a camera usually looks, is scanned mid-sweep.
// Rings are numbered by ascending elevation.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace raves::sim {

enum class LidarKind { LivoxAvia, Vlp16, Hdl64, Os1_128 };

LidarKind parseLidarKind(const std::string& name);  ///< "livox-avia", "vlp16", "hdl64", "os1-128"; InputError otherwise
std::string lidarKindName(LidarKind kind);

struct LidarModel {
  LidarKind kind = LidarKind::Vlp16;
  bool spinning = true;
  std::vector<double> elevations_deg;  ///< spinning: one per ring, ascending
  int columns_per_revolution = 0;      ///< spinning: firings per beam per revolution
  double rotation_hz = 10.0;           ///< spinning: revolutions per second (one sweep each)
  double points_per_second = 0.0;      ///< all beams together
  int beams = 0;
  double half_fov_horizontal_deg = 180.0;  ///< rosette: half-widths of its elliptic field of view
  double half_fov_vertical_deg = 0.0;
  double min_range = 0.5, max_range = 100.0;  ///< max_range: a perpendicular white target still returns here
  double range_noise_m = 0.03;                 ///< one sigma
  double beam_divergence_rad = 0.003;          ///< full angle of the footprint
  /// Spinning: fire only at azimuths from the first to the second angle (degrees, counter-clockwise from x,
  /// across 180 if the second is smaller), as the sensors' azimuth window settings do. Absent: all round.
  std::optional<std::array<double, 2>> azimuth_window_deg;
  double sweepSeconds() const { return spinning ? 1.0 / rotation_hz : 0.1; }
};

LidarModel lidarModel(LidarKind kind);

/// One laser firing.
struct Emission {
  double time;                 ///< sensor time, seconds
  Eigen::Vector3f direction;   ///< unit, LiDAR frame
  std::uint16_t ring;          ///< beam index
};

/// The firings with sensor time in [t_begin, t_end). Spinning sweeps repeat each revolution (time 0 starts
/// one), within the azimuth window if the model has one; the rosette never repeats, so a static sensor's cloud
/// densifies with integration time.
std::vector<Emission> emissions(const LidarModel& model, double t_begin, double t_end);

/// Whether a LiDAR-frame direction lies inside the model's field of view (ignoring range), azimuth window included.
bool inFieldOfView(const LidarModel& model, const Eigen::Vector3d& direction);

/// The same test for many directions, with the spinning models' elevation limits turned into sines once.
class FieldOfView {
 public:
  explicit FieldOfView(const LidarModel& model);
  bool contains(const Eigen::Vector3d& direction) const;

 private:
  const LidarModel& model_;
  double sin_lowest_ = 0, sin_highest_ = 0;
};

/// Whether an azimuth (radians, counter-clockwise from x) lies in a window of degrees as in LidarModel.
bool inAzimuthWindow(const std::array<double, 2>& window_deg, double azimuth);

}  // namespace raves::sim
