// `calibrate --bag --duration`: the window's sweeps of a simulated walk, recorded as a bag, are found moving and
// build a local map of every sweep in the frame of the sweep taken with the image; a static recording's are
// found static, to be accumulated.
#include <gtest/gtest.h>

#include "raves/bag/bag_reader.hpp"
#include "raves/bag/calibration_input.hpp"
#include "raves/mapping/local_map.hpp"
#include "raves/mapping/rig_motion.hpp"
#include "raves/sim/simulation.hpp"
#include "sample_recording.hpp"

using namespace raves;

namespace {

constexpr int kFrames = 3;

/// One sweep as a PointCloud2 of x y z intensity (float32), ring (uint16) and time (float64, after the sweep's start).
std::string sweepMessage(const PointCloud& sweep, std::int64_t stamp_ns) {
  constexpr std::uint32_t kStep = 32;
  std::string data(sweep.size() * kStep, '\0');
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    char* p = data.data() + i * kStep;
    std::memcpy(p, sweep.points[i].data(), 12);
    std::memcpy(p + 12, &sweep.intensity[i], 4);
    std::memcpy(p + 16, &sweep.ring[i], 2);
    std::memcpy(p + 24, &sweep.time[i], 8);
  }
  const std::vector<test::TestField> fields = {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 12, 7}, {"ring", 16, 4}, {"time", 24, 8}};
  return test::pointCloud2(test::Wire::Ros1, stamp_ns, std::uint32_t(sweep.size()), 1, fields, kStep, data);
}

/// A short simulated sequence recorded as a ROS 1 bag: each sweep stamped at its start, the image at its exposure.
std::filesystem::path recordSequence(const std::filesystem::path& dir, sim::MotionKind motion) {
  sim::SimulationOptions o;
  o.scene = sim::SceneKind::Indoor;
  o.lidar = sim::LidarKind::Vlp16;
  o.motion = motion;
  o.frames = kFrames;
  o.image_width = 64;
  o.seed = 5;
  const sim::SimulatedCase c = sim::simulate(o);
  const auto stamp = [](double t) { return test::kT0 + std::int64_t(std::llround((1.0 + t) * 1e9)); };  // image at t = 0
  std::vector<test::TestMessage> messages;
  for (int k = 0; k < kFrames; ++k) {
    const std::int64_t s = stamp(c.trajectory[k].t_start);
    messages.push_back({"/velodyne_points", "sensor_msgs/PointCloud2", s, sweepMessage(c.clouds[k], s)});
  }
  const std::string pixels(c.image.data.begin(), c.image.data.end());
  messages.push_back({"/camera/image_raw", "sensor_msgs/Image", stamp(0.0),
                      test::rawImage(test::Wire::Ros1, stamp(0.0), std::uint32_t(c.image.width), std::uint32_t(c.image.height),
                                     "bgr8", std::uint32_t(c.image.width * 3), pixels)});
  std::sort(messages.begin(), messages.end(), [](const auto& a, const auto& b) { return a.time_ns < b.time_ns; });
  const auto path = dir / (sim::motionKindName(motion) + ".bag");
  test::writeRos1Bag(path, messages, "lz4");
  return path;
}

BagCalibrationInput windowOf(const std::filesystem::path& path) {
  const auto bag = openBag(path);
  return loadCalibrationInput(*bag, {}, {0.0, 1.0}, /*with_camera_info=*/false);
}

TEST(WindowMotion, AWalkIsMovingAndBuildsALocalMapOfEverySweep) {
  const BagCalibrationInput input = windowOf(recordSequence(test::scratchDir(), sim::MotionKind::Walk));
  ASSERT_EQ(input.sweeps.size(), std::size_t(kFrames));
  EXPECT_EQ(input.image_sweep, 1u);  // the image is exposed mid-way through sweep frames / 2
  EXPECT_NEAR(input.time_offset_s(), 0.05, 1e-6);
  const mapping::RigMotion motion = mapping::measureRigMotion(input.sweeps.front(), input.sweeps.back());
  EXPECT_TRUE(motion.moving);
  // Walking at about 1.2 m/s, the last sweep starts 0.2 s after the first, about 0.25 m on.
  ASSERT_TRUE(motion.registered);
  EXPECT_NEAR(motion.translation_m, 0.25, 0.08);

  mapping::LocalMapOptions options;
  options.reference_sweep = int(input.image_sweep);
  const mapping::LocalMap map = mapping::buildLocalMap(input.sweeps, options);
  EXPECT_EQ(map.trajectory.size(), std::size_t(kFrames));
  EXPECT_EQ(map.reference_sweep, 1);
  std::size_t points = 0;
  for (const PointCloud& s : input.sweeps) points += s.size();
  EXPECT_EQ(map.cloud.size() + map.removed, points);
}

TEST(WindowMotion, AStaticRecordingIsStatic) {
  const BagCalibrationInput input = windowOf(recordSequence(test::scratchDir(), sim::MotionKind::Static));
  ASSERT_EQ(input.sweeps.size(), std::size_t(kFrames));
  const mapping::RigMotion motion = mapping::measureRigMotion(input.sweeps.front(), input.sweeps.back());
  EXPECT_FALSE(motion.moving);
  ASSERT_TRUE(motion.registered);
  // Measured 1.1 cm and 0.11 deg: two sparse sweeps with independent noise; the threshold is 5 cm and 0.5 deg.
  EXPECT_LT(motion.translation_m, 0.025);
  EXPECT_LT(motion.rotation_deg, 0.25);
}

}  // namespace
