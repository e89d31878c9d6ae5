#include <gtest/gtest.h>

#include <random>

#include "raves/calib/calibrate.hpp"
#include "raves/mapping/local_map.hpp"
#include "raves/sim/simulation.hpp"

using namespace raves;

namespace {

ImageU8 noiseImage(int w, int h) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> u(0, 255);
  ImageU8 image(w, h, 3);
  for (auto& v : image.data) v = std::uint8_t(u(rng));
  return image;
}

// A street of a Livox-like LiDAR, 2 s accumulated, default mounting.
sim::SimulatedCase simulatedStreet() {
  sim::SimulationOptions o;
  o.seed = 7;
  o.scene = sim::SceneKind::Outdoor;
  o.integration_s = 2.0;
  return sim::simulate(o);
}

Eigen::Isometry3d turnedTwoDegrees(Eigen::Isometry3d T) {
  T.linear() = expSO3(Eigen::Vector3d(1, -1, 0.5).normalized() * 2.0 * kDegToRad) * T.rotation();
  return T;
}

// Rotation error (deg) and camera-centre error (m) of a result.
std::pair<double, double> errors(const CalibrationResult& r, const Eigen::Isometry3d& truth) {
  return {rotationAngleDeg(r.T_camera_lidar.rotation() * truth.rotation().transpose()),
          (r.T_camera_lidar.inverse().translation() - truth.inverse().translation()).norm()};
}

}  // namespace

TEST(Calibrate, TooFewPointsIsAFailureWithAReason) {
  PointCloud cloud;
  cloud.points = {Eigen::Vector3f(5, 0, 0), Eigen::Vector3f(6, 1, 0)};
  const PinholeCamera camera(640, 480, 500, 500, 320, 240);
  const CalibrationResult r = calibrate(cloud, noiseImage(640, 480), camera);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure_reason.find("too few"), std::string::npos) << r.failure_reason;
}

TEST(Calibrate, AFlatFeaturelessSceneIsReportedAsFailed) {
  // A ground plane alone has no depth edges: nothing can fix the extrinsic, and the tool must say so.
  PointCloud cloud;
  for (float x = 2; x < 30; x += 0.1f)
    for (float y = -15; y < 15; y += 0.1f) cloud.points.emplace_back(x, y, -1.5f);
  const PinholeCamera camera(640, 480, 500, 500, 320, 240);
  const CalibrationResult r = calibrate(cloud, noiseImage(640, 480), camera);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.failure_reason.empty());
}

TEST(Calibrate, SimulatedStreetRotationFromARoughGuessAndAnHonestStatus) {
  const sim::SimulatedCase c = simulatedStreet();
  CalibrationOptions options;
  options.initial = turnedTwoDegrees(c.T_camera_lidar);
  const CalibrationResult r = calibrate(c.clouds.front(), c.image, *c.camera, options);
  const double rotation_error = rotationAngleDeg(r.T_camera_lidar.rotation() * c.T_camera_lidar.rotation().transpose());
  const double translation_error = (r.T_camera_lidar.translation() - c.T_camera_lidar.translation()).norm();
  EXPECT_LT(rotation_error, 0.5);  // measured 0.11 deg
  // The guess is judged on the same edges: the answer, 20 times nearer the truth, aligns them better.
  ASSERT_TRUE(r.statistics.count("initial_alignment_score"));
  EXPECT_GT(r.statistics.at("alignment_score"), r.statistics.at("initial_alignment_score"));
  for (const std::string& w : r.warnings) EXPECT_EQ(w.find("initial guess"), std::string::npos) << w;
  // The reported deviations reach at least as far as the restart from half a degree and 3 cm away ended.
  ASSERT_TRUE(r.covariance.has_value());
  const Vector6d sd = r.covariance->diagonal().cwiseSqrt();
  EXPECT_GE(sd.head<3>().norm() * kRadToDeg, r.statistics.at("restart_disagreement_deg") * (1 - 1e-9));
  EXPECT_GE(sd.tail<3>().norm(), r.statistics.at("restart_disagreement_m") * (1 - 1e-9));
  // Whatever the status says must be true: "ok" only for a result within 1 degree and 10 cm.
  if (r.ok) {
    EXPECT_LT(rotation_error, 1.0);
    EXPECT_LT(translation_error, 0.10);
  }
}

// A camera 1.6 m from the LiDAR (a roof LiDAR and a bumper camera): found from a rough guess; with no guess, a
// failure must say where the camera was looked for.
TEST(Calibrate, ACameraFarFromTheLidarIsFoundFromAGuess) {
  sim::SimulationOptions o;
  o.seed = 11;
  o.scene = sim::SceneKind::Outdoor;
  o.integration_s = 2.0;
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;  // looking along the LiDAR's x
  truth.translation() = -truth.linear() * Eigen::Vector3d(0.3, 1.5, -0.4);
  o.extrinsic = truth;
  const sim::SimulatedCase c = sim::simulate(o);
  const CalibrationResult blind = calibrate(c.clouds.front(), c.image, *c.camera);
  if (!blind.ok) {
    EXPECT_NE(blind.failure_reason.find("--initial"), std::string::npos) << blind.failure_reason;
  }
  CalibrationOptions options;
  Eigen::Isometry3d guess = turnedTwoDegrees(truth);
  guess.linear() = expSO3(Eigen::Vector3d(1, 0, 0) * 8.0 * kDegToRad) * guess.rotation();
  guess.translation() = -guess.linear() * Eigen::Vector3d(0.5, 1.3, -0.3);
  options.initial = guess;
  const CalibrationResult r = calibrate(c.clouds.front(), c.image, *c.camera, options);
  const auto [rotation_error, centre_error] = errors(r, truth);
  std::printf("camera 1.6 m away, from a guess 10 deg / 30 cm off: %.3f deg, %.1f cm\n", rotation_error, 100 * centre_error);
  EXPECT_TRUE(r.ok) << r.failure_reason;
  EXPECT_LT(rotation_error, 0.3);
  EXPECT_LT(centre_error, 0.03);
}

namespace {

struct Outcome {
  double rotation_deg = 0.0, centre_m = 0.0;
  bool ok = false;
};

// A dense scan of `o`'s scene mounted at random, calibrated with no guess: its errors and status, printed under
// `label`.
Outcome calibratedAtRandomWithNoGuess(const char* label, sim::SimulationOptions o) {
  o.integration_s = 2.0;
  o.random_extrinsic = true;
  const sim::SimulatedCase c = sim::simulate(o);
  const CalibrationResult r = calibrate(c.clouds.front(), c.image, *c.camera);
  const auto [rotation_error, centre_error] = errors(r, c.T_camera_lidar);
  std::printf("%s, no guess: %.3f deg, %.1f cm, %s\n", label, rotation_error, 100 * centre_error,
              r.ok ? "ok" : r.failure_reason.c_str());
  return {rotation_error, centre_error, r.ok};
}

}  // namespace

// A 190-degree fisheye beside a Livox-like LiDAR of a 70-degree view, mounted at random, calibrated with no guess:
// the search and every judge project through the fisheye model.
TEST(Calibrate, AFisheyeCameraMountedAtRandomIsCalibratedWithNoGuess) {
  sim::SimulationOptions o;
  o.seed = 9303;
  o.scene = sim::SceneKind::Indoor;
  o.camera = sim::CameraKind::Fisheye;
  o.min_overlap = 0.15;  // the LiDAR's view covers at most a fifth of the fisheye's image
  const Outcome r = calibratedAtRandomWithNoGuess("fisheye room", o);
  EXPECT_TRUE(r.ok);
  EXPECT_LT(r.rotation_deg, 0.3);
  EXPECT_LT(r.centre_m, 0.03);
}

// A dense scan of grass, rocks and trees whose camera sees mostly sky: the edges let the camera centre slide along
// the optical axis once a candidate is verified (1.98 deg / 118 cm off), and guided matching begun where the search
// proposed the rotation (0.68 deg / 44 cm off) pins it. Reported failed either way: its restart moves 14 cm.
TEST(Calibrate, GuidedMatchingFromTheSearchsProposalHoldsAWeakViewsCameraCentre) {
  sim::SimulationOptions o;
  o.seed = 7405;
  o.scene = sim::SceneKind::SemiStructured;
  const Outcome r = calibratedAtRandomWithNoGuess("semi-structured, mostly sky", o);
  EXPECT_LT(r.rotation_deg, 1.0);
  EXPECT_LT(r.centre_m, 0.2);
  if (r.ok) {
    EXPECT_LT(r.centre_m, 0.10);
  }
}

namespace {

// Ten sweeps of a moving rig mounted at random, calibrated on their local map with no guess: rotation and camera
// centre errors, printed with the status under `label`.
std::pair<double, double> localMapErrors(const char* label, std::uint64_t seed, sim::SceneKind scene, sim::LidarKind lidar,
                                         sim::MotionKind motion, int movers = 0) {
  sim::SimulationOptions o;
  o.seed = seed;
  o.scene = scene;
  o.lidar = lidar;
  o.motion = motion;
  o.frames = 10;
  o.movers = movers;
  o.random_extrinsic = true;
  const sim::SimulatedCase c = sim::simulate(o);
  const CalibrationResult r = calibrate(mapping::buildLocalMap(c.clouds).cloud, c.image, *c.camera);
  const auto measured = errors(r, c.T_camera_lidar);
  std::printf("%s, local map, no guess: %.3f deg, %.1f cm (%s)\n", label, measured.first, 100 * measured.second,
              r.ok ? "ok" : r.failure_reason.c_str());
  return measured;
}

}  // namespace

// A VLP-16 walked through a room: on its local map the intensity edges (outlines of pictures, doors, shelves)
// carry the calibration. With the intensity edges of a static rig's scans the same case ended 177 deg off
// (`bench/accuracy_cases_local_map.txt`, seed 7509).
TEST(Calibrate, ALocalMapOfASixteenBeamRoomIsCalibratedWithNoGuess) {
  const auto [rotation_error, centre_error] =
      localMapErrors("VLP-16 room", 7509, sim::SceneKind::Indoor, sim::LidarKind::Vlp16, sim::MotionKind::Walk);
  EXPECT_LT(rotation_error, 1.0);
  EXPECT_LT(centre_error, 0.10);
}

// An HDL-64 driven down a street: with no guess, PnP on wrong intensity matches put the camera 13 m away, and
// that pose won the verification (reported failed, with that translation).
TEST(Calibrate, AStreetsLocalMapIsCalibratedWithTheCameraNearTheLidar) {
  const auto [rotation_error, centre_error] =
      localMapErrors("HDL-64 street", 7601, sim::SceneKind::Outdoor, sim::LidarKind::Hdl64, sim::MotionKind::Drive, 3);
  EXPECT_LT(rotation_error, 1.0);
  EXPECT_LT(centre_error, 0.10);
}

TEST(Calibrate, AWideImageIsCalibratedAtTheWorkingWidthAndReportedInItsOwnPixels) {
  const sim::SimulatedCase c = simulatedStreet();
  CalibrationOptions options;
  options.initial = turnedTwoDegrees(c.T_camera_lidar);
  options.max_working_width_px = c.camera->width() / 2;
  CalibrationDiagnostics diagnostics;
  const CalibrationResult r = calibrate(c.clouds.front(), c.image, *c.camera, options, &diagnostics);
  const double rotation_error = rotationAngleDeg(r.T_camera_lidar.rotation() * c.T_camera_lidar.rotation().transpose());
  std::printf("at half width: %.3f deg, %.1f cm\n", rotation_error,
              100 * (r.T_camera_lidar.translation() - c.T_camera_lidar.translation()).norm());
  EXPECT_LT(rotation_error, 0.5);
  EXPECT_NEAR(r.statistics.at("working_scale"), 0.5, 1e-3);
  // The features are placed on the caller's image, not the working one (which is half as wide).
  ASSERT_GT(diagnostics.feature_pixels.size(), 100u);
  double max_x = 0;
  for (const auto& p : diagnostics.feature_pixels) {
    EXPECT_GE(p.x(), -0.5);
    EXPECT_LE(p.x(), c.camera->width() - 0.5);
    EXPECT_LE(p.y(), c.camera->height() - 0.5);
    max_x = std::max(max_x, p.x());
  }
  EXPECT_GT(max_x, 0.6 * c.camera->width());
}

namespace {

// A case as a recording in a vehicle's frame holds it, the LiDAR at `lidar_position`: the cloud moved there and
// the ground truth camera-from-vehicle.
struct InVehicleFrame {
  PointCloud cloud;
  Eigen::Isometry3d truth;
};

InVehicleFrame inVehicleFrame(const sim::SimulatedCase& c, const Eigen::Vector3d& lidar_position) {
  InVehicleFrame moved{c.clouds.front(), c.T_camera_lidar};
  translate(moved.cloud, lidar_position);
  moved.truth.translation() -= moved.truth.rotation() * lidar_position;
  return moved;
}

}  // namespace

TEST(Calibrate, ASpinningSweepInAVehicleFrameIsCalibratedFromItsSensor) {
  sim::SimulationOptions o;
  o.seed = 7103;
  o.scene = sim::SceneKind::Outdoor;
  o.lidar = sim::LidarKind::Hdl64;
  o.random_extrinsic = true;
  const sim::SimulatedCase c = sim::simulate(o);
  // A rear-axle frame: the LiDAR 1.2 m forward and 1.8 m up.
  const InVehicleFrame moved = inVehicleFrame(c, Eigen::Vector3d(1.2, -0.4, 1.8));
  CalibrationOptions options;
  options.initial = turnedTwoDegrees(moved.truth);
  const CalibrationResult r = calibrate(moved.cloud, c.image, *c.camera, options);
  const auto [rotation_error, centre_error] = errors(r, moved.truth);
  std::printf("in the vehicle frame: %.3f deg, %.1f cm\n", rotation_error, 100 * centre_error);
  EXPECT_LT(rotation_error, 0.5);
  EXPECT_LT(centre_error, 0.05);
  ASSERT_TRUE(r.statistics.count("lidar_origin_z_m"));
  EXPECT_NEAR(r.statistics.at("lidar_origin_x_m"), 1.2, 0.01);
  EXPECT_NEAR(r.statistics.at("lidar_origin_z_m"), 1.8, 0.01);
  EXPECT_FALSE(r.warnings.empty());
}

TEST(Calibrate, AGivenLidarPositionPlacesASolidStateCloudInAVehicleFrame) {
  // A Livox-like cloud has no rings to find its sensor from: the user says where it sits.
  const sim::SimulatedCase c = simulatedStreet();
  const Eigen::Vector3d lidar_position(2.1, 0.3, 1.5);
  const InVehicleFrame moved = inVehicleFrame(c, lidar_position);
  CalibrationOptions options;
  options.initial = turnedTwoDegrees(moved.truth);
  options.lidar_position = lidar_position;
  const CalibrationResult r = calibrate(moved.cloud, c.image, *c.camera, options);
  const auto [rotation_error, centre_error] = errors(r, moved.truth);
  std::printf("with the LiDAR's position given: %.3f deg, %.1f cm\n", rotation_error, 100 * centre_error);
  EXPECT_LT(rotation_error, 0.5);
  EXPECT_LT(centre_error, 0.05);
  EXPECT_NEAR(r.statistics.at("lidar_origin_x_m"), 2.1, 1e-9);
}

// A calibration re-checked after a small change: the guess is 1 deg and 5 cm off and trusted to 3 deg and 20 cm;
// the search looks no farther and the answer stays within that ball.
TEST(Calibrate, AGuessTrustedCloselyKeepsTheAnswerNearIt) {
  const sim::SimulatedCase c = simulatedStreet();
  Eigen::Isometry3d guess = c.T_camera_lidar;
  guess.linear() = expSO3(Eigen::Vector3d(0.3, -1, 0.6).normalized() * kDegToRad) * guess.rotation();
  const Eigen::Vector3d centre = c.T_camera_lidar.inverse().translation() + Eigen::Vector3d(1, 1, -1).normalized() * 0.05;
  guess.translation() = -(guess.linear() * centre);
  CalibrationOptions options;
  options.initial = guess;
  options.initial_radius_deg = 3.0;
  options.initial_trust_m = 0.2;
  const CalibrationResult r = calibrate(c.clouds.front(), c.image, *c.camera, options);
  const auto [rotation_error, centre_error] = errors(r, c.T_camera_lidar);
  const auto [from_guess_deg, from_guess_m] = errors(r, guess);
  std::printf("street from a guess 1 deg / 5 cm off, trusted to 3 deg / 20 cm: %.3f deg, %.1f cm (%s)\n",
              rotation_error, 100 * centre_error, r.ok ? "ok" : r.failure_reason.c_str());
  EXPECT_LE(from_guess_deg, 3.0);
  EXPECT_LE(from_guess_m, 0.2);
  EXPECT_LT(rotation_error, 0.5);
  EXPECT_LT(centre_error, 0.05);
}
