// Intensity edges lifted to 3D lie on the photo's edges under the ground truth, and run along them.
#include <gtest/gtest.h>

#include <cstdio>

#include "raves/core/transform.hpp"
#include "raves/features/image_edges.hpp"
#include "raves/features/intensity_edges.hpp"
#include "raves/sim/simulation.hpp"

namespace raves {
namespace {

struct Agreement {
  double near_edge = 0.0;  ///< fraction of projected edge points within 1 px of an image edge
  std::size_t tested = 0;
};

Agreement agreementWithImage(const std::vector<EdgePoint3D>& edges, const sim::SimulatedCase& c,
                             const Eigen::Isometry3d& T) {
  const EdgeDistanceMap dt = edgeDistanceTransform(detectImageEdges(c.image));
  Agreement a;
  std::size_t near = 0;
  for (const auto& e : edges) {
    const auto px = c.camera->project(T * e.point.cast<double>());
    if (!px || !c.camera->inImage(*px, 1)) continue;
    ++a.tested;
    near += dt.distance.at(int(std::lround(px->x())), int(std::lround(px->y()))) <= 1.0f;
  }
  a.near_edge = a.tested ? double(near) / double(a.tested) : 0.0;
  return a;
}

sim::SimulatedCase denseIndoorCase() {
  sim::SimulationOptions o;
  o.seed = 21;
  o.scene = sim::SceneKind::Indoor;
  o.integration_s = 1.0;
  o.image_width = 640;
  return sim::simulate(o);
}

TEST(IntensityEdges, LieOnImageEdgesUnderTheGroundTruthAndNotOneDegreeAway) {
  const sim::SimulatedCase c = denseIndoorCase();
  const auto edges = extractIntensityEdges(c.clouds.front());
  ASSERT_GT(edges.size(), 500u);
  for (const auto& e : edges) {
    EXPECT_EQ(e.kind, EdgeKind::IntensityChange);
    EXPECT_NEAR(e.direction.norm(), 1.0f, 1e-4f);
  }
  const Agreement truth = agreementWithImage(edges, c, c.T_camera_lidar);
  Eigen::Isometry3d off = c.T_camera_lidar;
  off.linear() = expSO3(Eigen::Vector3d(0.3, 1, 0).normalized() * 1.0 * kDegToRad) * off.rotation();
  const Agreement rotated = agreementWithImage(edges, c, off);
  ASSERT_GT(truth.tested, 300u);
  std::printf("within 1 px of an image edge: %.3f under the ground truth, %.3f rotated by 1 degree\n",
              truth.near_edge, rotated.near_edge);
  EXPECT_GT(truth.near_edge, 0.5);
  EXPECT_GT(truth.near_edge - rotated.near_edge, 0.1);
}

TEST(IntensityEdges, NoneWithoutIntensity) {
  sim::SimulatedCase c = denseIndoorCase();
  c.clouds.front().intensity.clear();
  EXPECT_TRUE(extractIntensityEdges(c.clouds.front()).empty());
}

}  // namespace
}  // namespace raves
