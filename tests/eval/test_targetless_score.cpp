// The targetless scores rank the ground truth above perturbed extrinsics, on simulated and on real pairs.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "raves/core/transform.hpp"
#include "raves/eval/targetless_score.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "raves/sim/simulation.hpp"
#include "test_support.hpp"

namespace raves {
namespace {

// 2-degree rotations about each camera axis and 10 cm shifts along each.
std::vector<Eigen::Isometry3d> perturbations(const Eigen::Isometry3d& T) {
  std::vector<Eigen::Isometry3d> out;
  for (int k = 0; k < 3; ++k) {
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    d.linear() = Eigen::AngleAxisd(2.0 * kDegToRad, Eigen::Vector3d::Unit(k)).toRotationMatrix();
    out.push_back(d * T);
    d = Eigen::Isometry3d::Identity();
    d.translation() = 0.1 * Eigen::Vector3d::Unit(k);
    out.push_back(d * T);
  }
  return out;
}

// Counts how many perturbations each score ranks below the truth.
void expectTruthPreferred(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                          const Eigen::Isometry3d& truth, const std::string& name, bool expect_mi) {
  const TargetlessScorer scorer(cloud, image, camera);
  const TargetlessScore best = scorer.score(truth);
  ASSERT_GT(best.edge_points_visible, 100u) << name;
  int edge_wins = 0, mi_wins = 0, n = 0;
  for (const auto& T : perturbations(truth)) {
    const TargetlessScore s = scorer.score(T);
    ++n;
    edge_wins += s.edge_alignment < best.edge_alignment;
    if (best.mutual_information_bits && s.mutual_information_bits) {
      mi_wins += *s.mutual_information_bits < *best.mutual_information_bits;
    }
    std::cout << name << ": edge " << s.edge_alignment << " vs truth " << best.edge_alignment << "; MI "
              << s.mutual_information_bits.value_or(-1) << " vs truth " << best.mutual_information_bits.value_or(-1)
              << "\n";
  }
  EXPECT_EQ(edge_wins, n) << name;
  if (expect_mi) {
    EXPECT_EQ(mi_wins, n) << name;
  }
}

TEST(TargetlessScore, SimulatedPairsPreferTheGroundTruth) {
  for (std::uint64_t seed : {2, 5}) {
    sim::SimulationOptions o;
    o.scene = sim::SceneKind::Outdoor;
    o.lidar = sim::LidarKind::Hdl64;
    o.image_scale = 0.5;
    o.seed = seed;
    const sim::SimulatedCase c = sim::simulate(o);
    expectTruthPreferred(c.clouds[0], c.image, *c.camera, c.T_camera_lidar, "sim seed " + std::to_string(seed), true);
  }
}

TEST(TargetlessScore, RealPairsPreferTheGroundTruth) {
  RAVES_REQUIRE_SHARED_DATA(data);
  const auto cases = nlohmann::json::parse(std::ifstream(data / "cases.json"))["cases"];
  for (const auto& entry : cases) {
    const std::string id = entry["id"];
    if (id != "kitti-train-000000" && id != "kitti-train-000003" && id != "lcecalib-vlp16-00000") continue;
    const PointCloud cloud = readPointCloud(data / entry["lidar"].get<std::string>());
    const ImageU8 image = readImage(data / entry["image"].get<std::string>());
    const auto camera = cameraFromJsonText(entry["camera"].dump());
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = entry["T_camera_lidar"][r][c];
    expectTruthPreferred(cloud, image, *camera, Eigen::Isometry3d(m), id, false);
  }
}

}  // namespace
}  // namespace raves
