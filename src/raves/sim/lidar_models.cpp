#include "raves/sim/lidar_models.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "raves/core/error.hpp"
#include "raves/core/transform.hpp"

namespace raves::sim {
namespace {

// HDL-64E: an upper block of 32 lasers from +2.0 to -8.33 deg in 1/3 deg steps and a lower block of 32 from
// -8.83 to -24.8 deg in ~1/2 deg steps, as in the datasheet (26.8 deg vertical field of view).
std::vector<double> hdl64Elevations() {
  std::vector<double> e;
  for (int i = 0; i < 32; ++i) e.push_back(2.0 - i * (10.33 / 31.0));
  for (int i = 0; i < 32; ++i) e.push_back(-8.83 - i * (15.97 / 31.0));
  std::sort(e.begin(), e.end());
  return e;
}

// Livox rosette: two counter-rotating prisms deflect each beam by the sum of two equal rotating vectors,
// e^{iat} + e^{-ibt} = 2 e^{i(a-b)t/2} cos((a+b)t/2): a line through the centre swept back and forth (petals)
// while it slowly turns. The incommensurate rates mean the curve never closes, so coverage keeps growing;
// like the real sensor it is densest in the centre. Half a turn takes ~0.1 s, ~155 petals per beam per turn.
constexpr double kTurn = 2 * std::numbers::pi * 5.13;       // (a - b) / 2
constexpr double kPetal = 2 * std::numbers::pi * 129.37;    // (a + b) / 2

}  // namespace

LidarKind parseLidarKind(const std::string& name) {
  if (name == "livox-avia") return LidarKind::LivoxAvia;
  if (name == "vlp16") return LidarKind::Vlp16;
  if (name == "hdl64") return LidarKind::Hdl64;
  if (name == "os1-128") return LidarKind::Os1_128;
  throw InputError("--lidar", "unknown LiDAR '" + name + "' (livox-avia, vlp16, hdl64, os1-128)");
}

std::string lidarKindName(LidarKind kind) {
  switch (kind) {
    case LidarKind::LivoxAvia: return "livox-avia";
    case LidarKind::Vlp16: return "vlp16";
    case LidarKind::Hdl64: return "hdl64";
    case LidarKind::Os1_128: return "os1-128";
  }
  return "";
}

LidarModel lidarModel(LidarKind kind) {
  LidarModel m;
  m.kind = kind;
  switch (kind) {
    case LidarKind::LivoxAvia:
      m.spinning = false;
      m.beams = 6;
      m.points_per_second = 240000;
      m.half_fov_horizontal_deg = 70.4 / 2;
      m.half_fov_vertical_deg = 77.2 / 2;
      m.min_range = 1.0;
      m.max_range = 190.0;
      m.range_noise_m = 0.02;
      m.beam_divergence_rad = 0.0049;  // 0.28 deg
      break;
    case LidarKind::Vlp16:
      for (int i = 0; i < 16; ++i) m.elevations_deg.push_back(-15.0 + 2.0 * i);
      m.columns_per_revolution = 1800;  // 0.2 deg at 10 Hz
      m.range_noise_m = 0.03;
      m.max_range = 100.0;
      m.beam_divergence_rad = 0.003;
      break;
    case LidarKind::Hdl64:
      m.elevations_deg = hdl64Elevations();
      m.columns_per_revolution = 2083;  // 0.1728 deg at 10 Hz
      m.range_noise_m = 0.02;
      m.max_range = 120.0;
      m.beam_divergence_rad = 0.002;
      break;
    case LidarKind::Os1_128:
      for (int i = 0; i < 128; ++i) m.elevations_deg.push_back(-22.5 + 45.0 * i / 127.0);
      m.columns_per_revolution = 1024;
      m.range_noise_m = 0.03;
      m.max_range = 120.0;
      m.beam_divergence_rad = 0.0031;  // 0.18 deg
      break;
  }
  if (m.spinning) {
    m.beams = int(m.elevations_deg.size());
    m.points_per_second = m.beams * m.columns_per_revolution * m.rotation_hz;
  }
  return m;
}

std::vector<Emission> emissions(const LidarModel& m, double t_begin, double t_end) {
  std::vector<Emission> out;
  if (t_end <= t_begin) return out;
  out.reserve(std::size_t((t_end - t_begin) * m.points_per_second) + m.beams);
  if (m.spinning) {
    std::vector<float> ce, se;
    for (double e : m.elevations_deg) ce.push_back(float(std::cos(e * kDegToRad))), se.push_back(float(std::sin(e * kDegToRad)));
    const double column_rate = m.columns_per_revolution * m.rotation_hz;
    // Whole firings from index bounds, with a tolerance, so that sweeps [kT, (k+1)T) all get the same count.
    const auto c_end = std::int64_t(std::ceil(t_end * column_rate - 1e-6));
    for (auto c = std::int64_t(std::ceil(t_begin * column_rate - 1e-6)); c < c_end; ++c) {
      const double t = double(c) / column_rate;
      const auto in_revolution = ((c % m.columns_per_revolution) + m.columns_per_revolution) % m.columns_per_revolution;
      const double azimuth = std::numbers::pi - 2 * std::numbers::pi * double(in_revolution) / m.columns_per_revolution;
      if (m.azimuth_window_deg && !inAzimuthWindow(*m.azimuth_window_deg, azimuth)) continue;
      const float ca = float(std::cos(azimuth)), sa = float(std::sin(azimuth));
      for (int r = 0; r < m.beams; ++r) out.push_back({t, Eigen::Vector3f(ce[r] * ca, ce[r] * sa, se[r]), std::uint16_t(r)});
    }
    return out;
  }
  const double rate = m.points_per_second;
  const double ax = m.half_fov_horizontal_deg * kDegToRad, ay = m.half_fov_vertical_deg * kDegToRad;
  const auto i_end = std::int64_t(std::ceil(t_end * rate - 1e-6));
  for (auto i = std::int64_t(std::ceil(t_begin * rate - 1e-6)); i < i_end; ++i) {
    const double t = double(i) / rate;
    const int beam = int(i % m.beams);
    // The six beams' patterns are turned by 30 degrees and phase-shifted against each other.
    const double turn = kTurn * t + std::numbers::pi * beam / m.beams;
    const double swing = std::cos(kPetal * t + 2 * std::numbers::pi * beam / m.beams);
    const double x = std::cos(turn) * swing, y = std::sin(turn) * swing;
    const double azimuth = ax * x, elevation = ay * y;
    out.push_back({t,
                   Eigen::Vector3f(float(std::cos(elevation) * std::cos(azimuth)), float(std::cos(elevation) * std::sin(azimuth)),
                                   float(std::sin(elevation))),
                   std::uint16_t(beam)});
  }
  return out;
}

bool inFieldOfView(const LidarModel& m, const Eigen::Vector3d& d) { return FieldOfView(m).contains(d); }

bool inAzimuthWindow(const std::array<double, 2>& window_deg, double azimuth) {
  const auto wrap = [](double degrees) { return degrees - 360.0 * std::floor(degrees / 360.0); };  // into [0, 360)
  return wrap(azimuth * kRadToDeg - window_deg[0]) <= wrap(window_deg[1] - window_deg[0]);
}

FieldOfView::FieldOfView(const LidarModel& model) : model_(model) {
  if (model.spinning) {
    sin_lowest_ = std::sin(model.elevations_deg.front() * kDegToRad);
    sin_highest_ = std::sin(model.elevations_deg.back() * kDegToRad);
  }
}

bool FieldOfView::contains(const Eigen::Vector3d& d) const {
  const LidarModel& m = model_;
  const double n = d.norm();
  if (n <= 0) return false;
  if (m.spinning)  // elevation between the rings, azimuth within the window
    return d.z() >= sin_lowest_ * n && d.z() <= sin_highest_ * n &&
           (!m.azimuth_window_deg || inAzimuthWindow(*m.azimuth_window_deg, std::atan2(d.y(), d.x())));
  const double elevation = std::asin(std::clamp(d.z() / n, -1.0, 1.0)) * kRadToDeg;
  if (d.x() <= 0) return false;
  const double azimuth = std::atan2(d.y(), d.x()) * kRadToDeg;
  const double u = azimuth / m.half_fov_horizontal_deg, v = elevation / m.half_fov_vertical_deg;
  return u * u + v * v <= 1.0;
}

}  // namespace raves::sim
