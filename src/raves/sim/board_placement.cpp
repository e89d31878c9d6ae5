#include "raves/sim/board_placement.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <optional>
#include <vector>

#include "raves/core/transform.hpp"
#include "raves/sim/ray_caster.hpp"

namespace raves::sim {
namespace {

constexpr int kAttempts = 300;       // per lighting of the scene
constexpr double kClearance = 0.15;  // metres free behind every board point along each sensor's rays
constexpr double kMinLightCosine = 0.2;
constexpr double kNear = 1.2, kNearest = 0.7;  // metres from the camera: the usual nearest, and in crowded views

// Points on the board's front face, rim included: where visibility, clearance and light are checked.
std::vector<Eigen::Vector3d> facePoints(const CheckerboardDesign& d, const Eigen::Isometry3d& T_world_board) {
  std::vector<Eigen::Vector3d> points;
  for (int j = 0; j <= 5; ++j)
    for (int i = 0; i <= 6; ++i)
      points.push_back(T_world_board * Eigen::Vector3d((i / 6.0 - 0.5) * d.width(), (j / 5.0 - 0.5) * d.height(), 0.0));
  return points;
}

class Rules {
 public:
  Rules(const Scene& scene, const CameraModel& camera, const Eigen::Isometry3d& T_world_camera, const LidarModel& lidar,
        const Eigen::Isometry3d& T_world_lidar)
      : scene_(scene), caster_(scene), camera_(camera), T_world_camera_(T_world_camera), T_camera_world_(T_world_camera.inverse()),
        lidar_(lidar), T_world_lidar_(T_world_lidar), T_lidar_world_(T_world_lidar.inverse()),
        margin_(std::max(3.0, 0.02 * std::min(camera.width(), camera.height()))) {}

  /// Bit k set: rule k (see kRuleNames) holds for a board at T_world_board. The rules that cast rays are skipped
  /// once the board can no longer meet more than `to_beat` of them.
  unsigned check(const CheckerboardDesign& d, const Eigen::Isometry3d& T_world_board, int to_beat) const {
    const std::vector<Eigen::Vector3d> points = facePoints(d, T_world_board);
    const Eigen::Vector3d centre = T_world_board.translation(), normal = T_world_board.linear().col(2);
    const Eigen::Vector3d to_camera = (T_world_camera_.translation() - centre).normalized();
    const auto all = [&](const auto& rule) { return std::all_of(points.begin(), points.end(), rule); };
    unsigned bits = 0;
    const auto set = [&](BoardRule rule, bool held) { bits |= unsigned(held) << rule; };
    set(kInView, all([&](const Eigen::Vector3d& p) { return imaged(p); }));
    set(kResolvable, resolvable(d, T_world_board));
    set(kFacing, std::acos(std::clamp(normal.dot(to_camera), -1.0, 1.0)) * kRadToDeg <= kMaxBoardTiltDeg);
    set(kAboveGround, all([](const Eigen::Vector3d& p) { return p.z() > 0.1; }));
    const auto hopeless = [&](int rules_left) { return std::popcount(bits) + rules_left <= to_beat; };
    if (hopeless(3)) return bits;
    set(kClearToCamera, all([&](const Eigen::Vector3d& p) { return clear(T_world_camera_.translation(), p); }));
    if (hopeless(2)) return bits;
    set(kLidarView, seenByLidar(points, centre));
    if (hopeless(1)) return bits;
    set(kLit, lit(points, normal));
    return bits;
  }

 private:
  std::optional<Eigen::Vector2d> pixel(const Eigen::Vector3d& world) const {
    const Eigen::Vector3d p = T_camera_world_ * world;
    if (p.z() < 0.1) return std::nullopt;
    return camera_.project(p);
  }
  bool imaged(const Eigen::Vector3d& world) const {
    const auto px = pixel(world);
    return px && camera_.inImage(*px, margin_);
  }
  // The image of one square at the board's centre, along both of its sides.
  bool resolvable(const CheckerboardDesign& d, const Eigen::Isometry3d& T_world_board) const {
    const auto c = pixel(T_world_board * Eigen::Vector3d::Zero());
    const auto x = pixel(T_world_board * Eigen::Vector3d(d.square, 0, 0)), y = pixel(T_world_board * Eigen::Vector3d(0, d.square, 0));
    return c && x && y && (*x - *c).norm() >= kMinSquarePixels && (*y - *c).norm() >= kMinSquarePixels;
  }
  // Nothing on the ray from `from` to `point`, nor within kClearance beyond it.
  bool clear(const Eigen::Vector3d& from, const Eigen::Vector3d& point) const {
    const Eigen::Vector3d d = point - from;
    const Ray ray{from.cast<float>(), d.normalized().cast<float>(), 0.0f};
    return !caster_.occluded(ray, float(d.norm() + kClearance));
  }
  // The LiDAR sees the centre and most of the face (a spinning LiDAR's band may be narrower than the board),
  // with nothing in front of any of it.
  bool seenByLidar(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& centre) const {
    if (!inFieldOfView(lidar_, T_lidar_world_ * centre)) return false;
    std::size_t inside = 0;
    for (const Eigen::Vector3d& p : points) {
      if (!inFieldOfView(lidar_, T_lidar_world_ * p)) continue;
      if (!clear(T_world_lidar_.translation(), p)) return false;
      ++inside;
    }
    return inside >= points.size() * 3 / 5;
  }
  // The whole face in the sun, or in the light of one lamp.
  bool lit(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& normal) const {
    const auto reaches = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& to, double distance) {
      const Ray ray{(p + 1e-3 * normal).cast<float>(), to.cast<float>(), 0.0f};
      return to.dot(normal) > kMinLightCosine && !caster_.occluded(ray, float(distance));
    };
    if (scene_.has_sun) {
      const Eigen::Vector3d sun = scene_.sun_direction.cast<double>();
      if (std::all_of(points.begin(), points.end(), [&](const auto& p) { return reaches(p, sun, 1e4); })) return true;
    }
    for (const PointLight& lamp : scene_.lights) {
      const auto by_lamp = [&](const Eigen::Vector3d& p) {
        const Eigen::Vector3d to = lamp.position.cast<double>() - p;
        return reaches(p, to.normalized(), to.norm());
      };
      if (std::all_of(points.begin(), points.end(), by_lamp)) return true;
    }
    return false;
  }

  const Scene& scene_;
  const RayCaster caster_;
  const CameraModel& camera_;
  const Eigen::Isometry3d T_world_camera_, T_camera_world_;
  const LidarModel& lidar_;
  const Eigen::Isometry3d T_world_lidar_, T_lidar_world_;
  const double margin_;
};

// Pixels per radian near the image centre, to size the board's distance.
double centralPixelsPerRadian(const CameraModel& camera) {
  const Eigen::Vector2d c(0.5 * camera.width(), 0.5 * camera.height());
  const auto a = camera.unproject(c), b = camera.unproject(c + Eigen::Vector2d(10, 0));
  if (!a || !b) return 0.5 * camera.width();
  return 10.0 / std::acos(std::clamp(a->dot(*b), -1.0, 1.0));
}

// A board near the image centre where the LiDAR also looks, facing the camera within a random turn, upright
// where it can be.
std::optional<Eigen::Isometry3d> drawPose(const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                                          const LidarModel& lidar, const Eigen::Matrix3d& R_lidar_world, double spread,
                                          double near, double far, Rng& rng) {
  const Eigen::Vector2d px(camera.width() * (0.5 + rng.uniform(-spread, spread)), camera.height() * (0.5 + rng.uniform(-spread, spread)));
  const double distance = rng.uniform(near, far), yaw = rng.uniform(-35, 35) * kDegToRad, pitch = rng.uniform(-35, 35) * kDegToRad;
  const auto bearing = camera.unproject(px);
  if (!bearing) return std::nullopt;
  const Eigen::Vector3d view = T_world_camera.linear() * *bearing;
  if (!inFieldOfView(lidar, R_lidar_world * view)) return std::nullopt;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(view.dot(up)) > 0.9) up = -T_world_camera.linear().col(1);  // looking straight down or up
  const Eigen::Vector3d side = view.cross(up).normalized();
  const Eigen::Vector3d normal = Eigen::AngleAxisd(yaw, up) * Eigen::AngleAxisd(pitch, side) * Eigen::Vector3d(-view);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d y = (up - up.dot(normal) * normal).normalized();
  T.linear().col(0) = y.cross(normal);
  T.linear().col(1) = y;
  T.linear().col(2) = normal;
  T.translation() = T_world_camera.translation() + distance * view;
  return T;
}

}  // namespace

CheckerboardTarget placeCheckerboard(Scene& scene, const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                                     const LidarModel& lidar, const Eigen::Isometry3d& T_world_lidar, Rng& rng) {
  const CheckerboardDesign design = drawCheckerboardDesign(rng);
  const double far = std::clamp(centralPixelsPerRadian(camera) * design.square / kMinSquarePixels, kNear, 5.0);
  struct Best {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    unsigned held = 0;
    int met = -1;
    Eigen::Vector3f sun;
  } best;
  // Squares cannot be resolved in an image too small for them at the nearest distance tried: then the search
  // ends once every other rule holds.
  const bool resolvable = centralPixelsPerRadian(camera) * design.square / kNearest >= kMinSquarePixels;
  const int wanted = int(kRuleNames.size()) - (resolvable ? 0 : 1);
  // The sun as drawn, then turned about the vertical: to the other side of the sky, then along the street.
  const Eigen::Vector3f sun = scene.sun_direction;
  const auto lacks_light = [&] { return best.met < 0 || !(best.held >> kLit & 1u); };
  for (int lighting = 0; lighting < (scene.has_sun ? 4 : 1) && best.met < wanted && (lighting == 0 || lacks_light()); ++lighting) {
    const float turn = std::array{0.0f, 180.0f, 90.0f, 270.0f}[std::size_t(lighting)] * float(kDegToRad);
    scene.sun_direction = Eigen::AngleAxisf(turn, Eigen::Vector3f::UnitZ()) * sun;
    const Rules rules(scene, camera, T_world_camera, lidar, T_world_lidar);
    for (int attempt = 0; attempt < kAttempts && best.met < wanted; ++attempt) {
      const double spread = 0.1 + 0.4 * attempt / kAttempts;  // from the image centre outwards
      const double near = attempt < kAttempts / 2 ? kNear : kNearest;  // closer only when the view is crowded
      const auto pose = drawPose(camera, T_world_camera, lidar, T_world_lidar.linear().transpose(), spread, near, far, rng);
      if (!pose) continue;
      const unsigned held = rules.check(design, *pose, best.met);
      if (std::popcount(held) > best.met) best = {*pose, held, std::popcount(held), scene.sun_direction};
    }
  }
  scene.sun_direction = best.sun;
  CheckerboardTarget target = addCheckerboard(scene, design, best.pose);
  for (std::size_t k = 0; k < kRuleNames.size(); ++k)
    if (!(best.held >> k & 1u)) target.unmet_rules.push_back(kRuleNames[k]);
  return target;
}

}  // namespace raves::sim
