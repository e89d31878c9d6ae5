// The trajectory files: TUM lines and JSON poses read back as written.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "raves/mapping/trajectory_io.hpp"
#include "test_support.hpp"

namespace raves::mapping {
namespace {

LocalMap twoSweeps() {
  LocalMap map;
  map.reference_sweep = 1;
  map.period_s = 0.1;
  map.removed = 7;
  Vector6d xi;
  xi << 0.01, 0.02, -0.03, 0.5, -0.1, 0.02;
  const Vector6d change = (Vector6d() << 0.002, -0.001, 0.0, 0.03, 0.0, -0.01).finished();
  map.trajectory.push_back({expSE3(-xi), xi, change, 0.012, 900, 3});
  map.trajectory.push_back({Eigen::Isometry3d::Identity(), xi, Vector6d::Zero(), 0.0, 0, 4});
  return map;
}

TEST(TrajectoryIo, TumLinesAreTimeTranslationQuaternion) {
  const LocalMap map = twoSweeps();
  const auto path = test::scratchDir() / "trajectory.tum";
  writeTrajectoryTum(path, map);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.front(), '#');
  std::getline(in, line);
  std::istringstream fields(line);
  double t, x, y, z, qx, qy, qz, qw;
  fields >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
  EXPECT_NEAR(t, -0.1, 1e-9);  // one sweep before the reference
  const Eigen::Isometry3d T = map.trajectory[0].T_map_lidar;
  EXPECT_NEAR(x, T.translation().x(), 1e-8);
  EXPECT_NEAR(y, T.translation().y(), 1e-8);
  EXPECT_NEAR(z, T.translation().z(), 1e-8);
  const Eigen::Quaterniond q(qw, qx, qy, qz);
  EXPECT_LT(rotationAngleDeg(q.toRotationMatrix() * T.rotation().transpose()), 1e-6);
  std::getline(in, line);
  EXPECT_EQ(line, "0.000000 0.000000000 0.000000000 0.000000000 0.000000000 0.000000000 0.000000000 1.000000000");
}

TEST(TrajectoryIo, JsonHoldsStartMidAndEndPoses) {
  const LocalMap map = twoSweeps();
  const auto path = test::scratchDir() / "trajectory.json";
  writeTrajectoryJson(path, map);
  std::ifstream in(path);
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["reference_sweep"], 1);
  EXPECT_EQ(doc["removed_points"], 7);
  ASSERT_EQ(doc["sweeps"].size(), 2u);
  const auto& s = doc["sweeps"][0];
  EXPECT_EQ(s["correspondences"], 900);
  EXPECT_EQ(s["removed_points"], 3);
  const Eigen::Isometry3d end = map.trajectory[0].end();
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) EXPECT_NEAR(double(s["T_map_lidar_end"][r][col]), end(r, col), 1e-12);
  // The end under constant acceleration: half a period's motion and a quarter of its change.
  const Eigen::Isometry3d expected_end = map.trajectory[0].T_map_lidar * expSE3(0.5 * map.trajectory[0].twist +
                                                                                 0.25 * map.trajectory[0].acceleration);
  EXPECT_LT((end.matrix() - expected_end.matrix()).norm(), 1e-12);
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(double(s["acceleration"][k]), map.trajectory[0].acceleration[k]);
}

}  // namespace
}  // namespace raves::mapping
