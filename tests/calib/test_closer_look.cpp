// The closer look: its grid covers the ball it names, and from a pose whose rotation is degrees off (beyond what
// a polish from there climbs) it brings back a peak next to the truth.
#include <gtest/gtest.h>

#include "raves/calib/closer_look.hpp"
#include "raves/calib/pair_evidence.hpp"
#include "raves/core/transform.hpp"
#include "simulated_scenes.hpp"

namespace raves {
namespace {

TEST(CloserLook, TheGridIsEveryStepOfTheTangentSpaceWithinTheRadius) {
  const Eigen::Matrix3d R = expSO3(Eigen::Vector3d(0.3, -1.2, 2.0));
  const std::vector<Eigen::Matrix3d> grid = localRotationGrid(R, 2.0, 1.0);
  // Integer points of norm at most 2: the origin, 6 at 1, 12 at sqrt 2, 8 at sqrt 3, 6 at 2.
  ASSERT_EQ(grid.size(), 33u);
  int at_start = 0;
  for (const Eigen::Matrix3d& G : grid) {
    const double angle = rotationAngleDeg(G * R.transpose());
    EXPECT_LE(angle, 2.0 + 1e-9);
    if (angle < 1e-9) ++at_start;
  }
  EXPECT_EQ(at_start, 1);
  EXPECT_EQ(localRotationGrid(R, 12.0, 1.0).size(), 7153u);  // the count of integer points within radius 12
}

TEST(CloserLook, FindsTheTruthFromARotationDegreesOff) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  const PairEvidence e(rangeFiltered(c.clouds.front(), 0.5, 120.0), c.image, *c.camera);
  const std::vector<ScoredEdges> middle{{&e.search_sample, &e.scorers.middle}},
      fine{{&e.search_sample, &e.scorers.fine}};

  // Turned 7 degrees about the camera centre, which is 4 cm off.
  const Eigen::Vector3d true_centre = c.T_camera_lidar.inverse().translation();
  Eigen::Isometry3d start = c.T_camera_lidar;
  start.linear() = expSO3(Eigen::Vector3d(0.6, -0.3, 0.8).normalized() * 7 * kDegToRad) * start.linear();
  start.translation() = -(start.linear() * (true_centre + Eigen::Vector3d(0.03, -0.02, 0.02)));

  const std::vector<RotationCandidate> peaks = lookCloser(middle, fine, start);
  ASSERT_FALSE(peaks.empty());
  EXPECT_LE(peaks.size(), 2u);
  for (std::size_t i = 1; i < peaks.size(); ++i) EXPECT_GE(peaks[i - 1].score, peaks[i].score);
  const Eigen::Isometry3d& best = peaks.front().T_camera_lidar;
  const double rotation_error_deg = rotationAngleDeg(best.rotation() * c.T_camera_lidar.rotation().transpose());
  const double centre_error_m = (best.inverse().translation() - true_centre).norm();
  std::printf("closer look from 7 deg off: %.2f deg, %.1f cm from the truth\n", rotation_error_deg,
              100 * centre_error_m);
  EXPECT_LT(rotation_error_deg, 0.5);
  EXPECT_LT(centre_error_m, 0.06);
  EXPECT_GT(peaks.front().score, 0.9 * combinedScore(fine, c.T_camera_lidar));
}

}  // namespace
}  // namespace raves
