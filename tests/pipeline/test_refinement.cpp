// The coarse-to-fine edge refinement on its own: from a start 1 degree and 5 cm off the ground truth of a
// simulated dense scene, it moves most of the way to the truth; two scenes of one rig refine together, and their
// combined score weighs each by its points.
#include <gtest/gtest.h>

#include <algorithm>

#include "raves/calib/edge_pyramid.hpp"
#include "raves/calib/first_estimate.hpp"
#include "raves/calib/lidar_edges.hpp"
#include "raves/calib/refine_edges.hpp"
#include "raves/core/transform.hpp"
#include "raves/sim/simulation.hpp"
#include "simulated_scenes.hpp"

namespace raves {
namespace {

// The truth turned 1 degree and moved 5.2 cm: the start of both refinements below.
Eigen::Isometry3d startNear(const Eigen::Isometry3d& truth) {
  Eigen::Isometry3d start = truth;
  start.linear() = expSO3(Eigen::Vector3d(1, -2, 0.5).normalized() * 1.0 * kDegToRad) * start.rotation();
  start.translation() += Eigen::Vector3d(0.03, 0.03, -0.03);
  return start;
}

TEST(Refinement, ConvergesFromOneDegreeAndFiveCentimetres) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  const LidarEdges edges = extractLidarEdges(c.clouds.front());
  const EdgePyramid pyramid(c.image, *c.camera);
  const OptimisationResult r = refineWithEdges(edges.groups(), {}, pyramid, startNear(c.T_camera_lidar), {});
  const double rotation_error = rotationAngleDeg(r.T_camera_lidar.rotation() * c.T_camera_lidar.rotation().transpose());
  const double translation_error = (r.T_camera_lidar.translation() - c.T_camera_lidar.translation()).norm();
  std::printf("from 1 deg / 5.2 cm: %.3f deg, %.1f cm, %zu features\n", rotation_error, 100 * translation_error,
              r.active);
  // Measured 0.38 deg / 2.7 cm (0.16 deg / 1.2 cm on the simulator's previous renderer): at least halves the
  // start's error, not yet the 0.1 deg aimed for.
  EXPECT_LT(rotation_error, 0.5);
  EXPECT_LT(translation_error, 0.04);
}

TEST(Refinement, TwoScenesOfOneRigRefineTogether) {
  sim::SimulationOptions o;
  o.seed = 31;
  o.scene = sim::SceneKind::Indoor;
  o.integration_s = 1.0;
  o.random_extrinsic = true;
  const sim::SimulatedCase a = sim::simulate(o);
  o.seed = 32;
  o.scene = sim::SceneKind::Outdoor;
  o.random_extrinsic = false;
  o.extrinsic = a.T_camera_lidar;
  const sim::SimulatedCase b = sim::simulate(o);
  const LidarEdges edges_a = extractLidarEdges(a.clouds.front()), edges_b = extractLidarEdges(b.clouds.front());
  const EdgePyramid pyramid_a(a.image, *a.camera), pyramid_b(b.image, *b.camera);
  const OptimisationResult r = refineWithEdges({{edges_a.groups(), &pyramid_a}, {edges_b.groups(), &pyramid_b}},
                                               {}, startNear(a.T_camera_lidar), {});
  const double rotation_error = rotationAngleDeg(r.T_camera_lidar.rotation() * a.T_camera_lidar.rotation().transpose());
  const double translation_error = (r.T_camera_lidar.translation() - a.T_camera_lidar.translation()).norm();
  std::printf("two scenes from 1 deg / 5.2 cm: %.3f deg, %.1f cm, %zu features\n", rotation_error,
              100 * translation_error, r.active);
  // Measured 0.023 deg / 0.5 cm, where the indoor scene alone (above, with twice the integration) ends 0.38 deg /
  // 2.7 cm off.
  EXPECT_LT(rotation_error, 0.2);
  EXPECT_LT(translation_error, 0.02);
  // Both scenes contribute factors, each tagged with its pair.
  ASSERT_EQ(r.pairs.size(), r.active);
  const auto from_b = std::count(r.pairs.begin(), r.pairs.end(), 1);
  EXPECT_GT(from_b, 50);
  EXPECT_GT(std::count(r.pairs.begin(), r.pairs.end(), 0), 50);

  // The combined score is the point-weighted mean of the pairs' scores; one pair's is exactly its own.
  const SearchScorers scorers_a(pyramid_a.finest().edges, *a.camera), scorers_b(pyramid_b.finest().edges, *b.camera);
  const EdgeCloud sample_a = subsampled(edges_a.all(), 1000), sample_b = subsampled(edges_b.all(), 3000);
  const double score_a = scorers_a.fine.score(sample_a, a.T_camera_lidar);
  const double score_b = scorers_b.fine.score(sample_b, a.T_camera_lidar);
  EXPECT_GT(score_a, 0.02);
  EXPECT_GT(score_b, 0.02);
  EXPECT_EQ(combinedScore({{&sample_a, &scorers_a.fine}}, a.T_camera_lidar), score_a);
  const double na = double(sample_a.size()), nb = double(sample_b.size());
  EXPECT_NEAR(combinedScore({{&sample_a, &scorers_a.fine}, {&sample_b, &scorers_b.fine}}, a.T_camera_lidar),
              (na * score_a + nb * score_b) / (na + nb), 1e-12);
}

}  // namespace
}  // namespace raves
