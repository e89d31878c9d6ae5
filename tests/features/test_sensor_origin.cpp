// Where a spinning LiDAR sits in its cloud's frame: found from its rings' cones when the cloud was moved into
// another frame (simulated sweeps exactly, a real KITTI sweep to the spread of its lasers' own origins), and
// nothing when it sits at the origin or the cloud has no rings.
#include <gtest/gtest.h>

#include <fstream>

#include "raves/features/sensor_origin.hpp"
#include "raves/sim/simulation.hpp"
#include "test_support.hpp"

namespace raves {
namespace {

const Eigen::Vector3d kVehicleOffset(1.2, -0.4, 1.8);  // a roof mount seen from a rear-axle frame

PointCloud moved(PointCloud cloud, const Eigen::Vector3d& by) {
  translate(cloud, by);
  return cloud;
}

PointCloud simulatedSweep(sim::LidarKind lidar) {
  sim::SimulationOptions o;
  o.seed = 12;
  o.lidar = lidar;
  o.scene = sim::SceneKind::Outdoor;
  return sim::simulate(o).clouds.front();
}

TEST(SensorOrigin, FoundExactlyInSimulatedSweepsMovedIntoAVehicleFrame) {
  for (const auto lidar : {sim::LidarKind::Vlp16, sim::LidarKind::Hdl64, sim::LidarKind::Os1_128}) {
    const PointCloud sweep = simulatedSweep(lidar);
    EXPECT_FALSE(offsetSpinningOrigin(sweep)) << sim::lidarKindName(lidar) << " at the origin";
    const auto found = offsetSpinningOrigin(moved(sweep, kVehicleOffset));
    ASSERT_TRUE(found) << sim::lidarKindName(lidar);
    EXPECT_LT((*found - kVehicleOffset).norm(), 0.01) << sim::lidarKindName(lidar);
    // Without the ring channel, runs of the scan order stand for rings; the simulator stores a sweep azimuth by
    // azimuth, so its runs mix rings: the fit must then give up, not answer wrong.
    PointCloud unringed = moved(sweep, kVehicleOffset);
    unringed.ring.clear();
    if (const auto from_order = offsetSpinningOrigin(unringed)) {
      EXPECT_LT((*from_order - kVehicleOffset).norm(), 0.01) << sim::lidarKindName(lidar);
    }
  }
}

TEST(SensorOrigin, NothingForASolidStateAccumulation) {
  sim::SimulationOptions o;
  o.seed = 12;
  o.integration_s = 1.0;
  const PointCloud rosette = sim::simulate(o).clouds.front();
  EXPECT_FALSE(offsetSpinningOrigin(rosette));
  EXPECT_FALSE(offsetSpinningOrigin(moved(rosette, kVehicleOffset)));
}

// KITTI .bin: float32 x y z intensity per point, stored ring by ring.
PointCloud readKittiBin(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  PointCloud cloud;
  float v[4];
  while (in.read(reinterpret_cast<char*>(v), sizeof v)) cloud.points.emplace_back(v[0], v[1], v[2]);
  return cloud;
}

TEST(SensorOrigin, RealKittiSweepsMovedIntoAVehicleFrame) {
  RAVES_REQUIRE_SHARED_DATA(data);
  for (const char* name : {"000000", "000003", "000005"}) {
    const auto path = data / "kitti/training/velodyne" / (std::string(name) + ".bin");
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    const PointCloud sweep = readKittiBin(path);
    EXPECT_FALSE(offsetSpinningOrigin(sweep)) << name << " at the origin";
    const auto fit = fitSpinningOrigin(moved(sweep, kVehicleOffset));
    ASSERT_TRUE(fit) << name;
    std::printf("%s: apex %.3f %.3f %.3f m, scatter %.3f deg (%.3f from the origin)\n", name, fit->position.x(),
                fit->position.y(), fit->position.z(), fit->scatter_deg, fit->scatter_at_origin_deg);
    // The HDL-64's two blocks of lasers leave the housing at different heights: the one apex that fits all
    // cones lies about 20 cm above the sweep's own origin (measured on six KITTI sweeps: 17-22 cm, 1-11 cm aside).
    EXPECT_LT((fit->position - kVehicleOffset).norm(), 0.3) << name;
    EXPECT_TRUE(offsetSpinningOrigin(moved(sweep, kVehicleOffset))) << name;
  }
}

}  // namespace
}  // namespace raves
