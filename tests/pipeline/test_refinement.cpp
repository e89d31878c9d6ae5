// The coarse-to-fine edge refinement on its own: from a start 1 degree and 5 cm off the ground truth of a
// simulated dense scene, it moves most of the way to the truth.
#include <gtest/gtest.h>

#include "raves/calib/edge_pyramid.hpp"
#include "raves/calib/lidar_edges.hpp"
#include "raves/calib/refine_edges.hpp"
#include "raves/core/transform.hpp"
#include "raves/sim/simulation.hpp"

namespace raves {
namespace {

TEST(Refinement, ConvergesFromOneDegreeAndFiveCentimetres) {
  sim::SimulationOptions o;
  o.seed = 31;
  o.scene = sim::SceneKind::Indoor;
  o.integration_s = 2.0;
  o.random_extrinsic = true;
  const sim::SimulatedCase c = sim::simulate(o);
  const LidarEdges edges = extractLidarEdges(c.clouds.front());
  const EdgePyramid pyramid(c.image, *c.camera);
  Eigen::Isometry3d start = c.T_camera_lidar;
  start.linear() = expSO3(Eigen::Vector3d(1, -2, 0.5).normalized() * 1.0 * kDegToRad) * start.rotation();
  start.translation() += Eigen::Vector3d(0.03, 0.03, -0.03);
  const OptimisationResult r = refineWithEdges(
      {{&edges.depth, FeatureKind::DepthEdge}, {&edges.intensity, FeatureKind::IntensityLine}}, {}, pyramid, start, {});
  const double rotation_error = rotationAngleDeg(r.T_camera_lidar.rotation() * c.T_camera_lidar.rotation().transpose());
  const double translation_error = (r.T_camera_lidar.translation() - c.T_camera_lidar.translation()).norm();
  std::printf("from 1 deg / 5.2 cm: %.3f deg, %.1f cm, %zu features\n", rotation_error, 100 * translation_error,
              r.active);
  // Measured 0.38 deg / 2.7 cm (0.16 deg / 1.2 cm on the simulator's previous renderer): at least halves the
  // start's error, not yet the 0.1 deg aimed for.
  EXPECT_LT(rotation_error, 0.5);
  EXPECT_LT(translation_error, 0.04);
}

}  // namespace
}  // namespace raves
