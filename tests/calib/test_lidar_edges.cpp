// The LiDAR edges by kind, and which of them judge an alignment: ring edges on spinning sweeps only.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "raves/calib/lidar_edges.hpp"
#include "raves/calib/pair_evidence.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "raves/sim/simulation.hpp"
#include "test_support.hpp"

namespace raves {
namespace {

sim::SimulatedCase simulated(sim::LidarKind lidar) {
  sim::SimulationOptions o;
  o.seed = 5;
  o.lidar = lidar;
  o.integration_s = lidar == sim::LidarKind::LivoxAvia ? 1.0 : 0.1;
  return sim::simulate(o);
}

TEST(LidarEdges, SpinningSweepsAreJudgedByTheirRingEdgesAlone) {
  const sim::SimulatedCase c = simulated(sim::LidarKind::Hdl64);
  const LidarEdges edges = extractLidarEdges(c.clouds.front());
  ASSERT_GT(edges.ring.size(), 100u);
  ASSERT_GT(edges.depth.size(), 100u);
  const EdgeCloud scoring = edges.scoring();
  ASSERT_EQ(scoring.size(), edges.ring.size());
  EXPECT_EQ(scoring.points.front(), edges.ring.points.front());
  EXPECT_EQ(edges.all().size(), edges.depth.size() + edges.ring.size() + edges.intensity.size());
  EXPECT_EQ(edges.groups().size(), 3u);
}

// Two sweeps merged: from one viewpoint (a rig that stood still) every ring stays a ring, and its edges judge as
// in one sweep; from two (a moving rig's map) the rings no longer meet in one cone apex: a dense cloud, with no
// ring edges and intensity edges as for any accumulation.
TEST(LidarEdges, MergedSweepsKeepRingEdgesOnlyFromOneViewpoint) {
  sim::SimulationOptions o;
  o.seed = 5;
  o.lidar = sim::LidarKind::Hdl64;
  o.frames = 2;
  const sim::SimulatedCase c = sim::simulate(o);
  PointCloud still = c.clouds[0];
  still.append(c.clouds[1]);
  const LidarEdges from_one = extractLidarEdges(still);
  EXPECT_GT(from_one.ring.size(), 100u);
  EXPECT_EQ(from_one.intensity.size(), 0u);

  PointCloud moved = c.clouds.front();
  for (Eigen::Vector3f& p : moved.points) p += Eigen::Vector3f(1.0f, 0.3f, 0.0f);
  PointCloud two_viewpoints = c.clouds.front();
  two_viewpoints.append(moved);
  const LidarEdges from_two = extractLidarEdges(two_viewpoints);
  EXPECT_EQ(from_two.ring.size(), 0u);
  EXPECT_GT(from_two.intensity.size(), 0u);
  EXPECT_EQ(from_two.scoring().size(), from_two.all().size());
}

TEST(LidarEdges, SolidStateCloudsAreJudgedByEveryEdge) {
  const sim::SimulatedCase c = simulated(sim::LidarKind::LivoxAvia);
  const LidarEdges edges = extractLidarEdges(c.clouds.front());
  EXPECT_EQ(edges.ring.size(), 0u);
  ASSERT_GT(edges.depth.size() + edges.intensity.size(), 100u);
  EXPECT_EQ(edges.scoring().size(), edges.all().size());
}

// A real VLP-16 sweep (LCE-Calib, 16 rings, strongly distorted camera): the held-out alignment of its scoring
// edges is highest with the camera centre where the target-based ground truth puts it, not 30 cm along the
// optical axis either way (the direction a single sweep constrains least).
TEST(LidarEdges, RealSparseSweepScoresHighestAtTheTrueCameraCentre) {
  RAVES_REQUIRE_SHARED_DATA(data);
  const auto cases = nlohmann::json::parse(std::ifstream(data / "cases.json"))["cases"];
  const auto entry = std::find_if(cases.begin(), cases.end(),
                                  [](const auto& e) { return e["id"] == "lcecalib-vlp16-00000"; });
  ASSERT_NE(entry, cases.end());
  const std::filesystem::path camera_file = test::scratchDir() / "camera.json";
  std::ofstream(camera_file) << (*entry)["camera"].dump();
  const auto camera = readCamera(camera_file);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) m(r, k) = (*entry)["T_camera_lidar"][r][k];
  const Eigen::Isometry3d truth(m);

  const PairEvidence evidence(rangeFiltered(readPointCloud(data / (*entry)["lidar"].get<std::string>()), 0.5, 120),
                              readImage(data / (*entry)["image"].get<std::string>()), *camera);
  ASSERT_GT(evidence.edges_by_kind.ring.size(), 100u);
  const std::vector<ScoredEdges> held_out{{&evidence.held_out_sample, &evidence.scorers.fine}};
  const double at_truth = combinedScore(held_out, truth);
  for (const double shift : {-0.3, 0.3}) {
    Eigen::Isometry3d moved = truth;
    moved.translation().z() += shift;
    EXPECT_GT(at_truth, 1.5 * combinedScore(held_out, moved)) << "camera centre moved " << shift << " m";
  }
}

}  // namespace
}  // namespace raves
