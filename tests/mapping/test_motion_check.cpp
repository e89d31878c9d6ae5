// A local map's trajectory judged by the accelerations it implies.
#include <gtest/gtest.h>

#include "raves/mapping/motion_check.hpp"

namespace raves::mapping {
namespace {

LocalMap drivenAlongX(const std::vector<double>& x, double period_s) {
  LocalMap map;
  map.period_s = period_s;
  for (const double position : x) {
    SweepMotion motion;
    motion.T_map_lidar.translation() = Eigen::Vector3d(position, 0, 0);
    map.trajectory.push_back(motion);
  }
  return map;
}

TEST(MotionCheck, SteadyDriveHasNoJump) {
  const auto jump = largestMotionJump(drivenAlongX({-1.52, -0.76, 0, 0.76, 1.52}, 0.1));
  ASSERT_TRUE(jump);
  EXPECT_NEAR(jump->acceleration_mps2, 0.0, 1e-9);
}

TEST(MotionCheck, ASweepLeftBehindIsAJumpNoRigMakes) {
  // The first sweep after the reference (2) stayed 0.68 m short; the next was registered to it.
  const auto jump = largestMotionJump(drivenAlongX({-1.52, -0.76, 0, 0.08, 0.84, 1.60}, 0.1));
  ASSERT_TRUE(jump);
  EXPECT_EQ(jump->sweep, 3);  // 0.76 m in one period, then 0.08 m (and back to 0.76 m at sweep 4)
  EXPECT_NEAR(jump->acceleration_mps2, 68.0, 1e-6);
  EXPECT_GT(jump->acceleration_mps2, kImplausibleAccelerationMps2);
}

TEST(MotionCheck, TooFewSweepsToTell) {
  EXPECT_FALSE(largestMotionJump(drivenAlongX({0, 0.76}, 0.1)));
  EXPECT_FALSE(largestMotionJump(drivenAlongX({0, 0.76, 1.52}, 0.0)));
}

}  // namespace
}  // namespace raves::mapping
