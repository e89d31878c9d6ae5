// The centre sweep: from a pose whose camera centre is decimetres off, with its rotation a little off too, the
// best swept centre (its rotation re-fitted) lies next to the truth's.
#include <gtest/gtest.h>

#include "raves/calib/centre_sweep.hpp"
#include "raves/calib/pair_evidence.hpp"
#include "raves/core/transform.hpp"
#include "simulated_scenes.hpp"

namespace raves {
namespace {

TEST(CentreSweep, FindsTheCentreADisplacedPoseMissed) {
  const sim::SimulatedCase c = test::denseIndoorScene();
  const PairEvidence e(rangeFiltered(c.clouds.front(), 0.5, 120.0), c.image, *c.camera);
  const std::vector<ScoredEdges> coarse{{&e.search_sample, &e.scorers.coarse}},
      middle{{&e.search_sample, &e.scorers.middle}}, fine{{&e.search_sample, &e.scorers.fine}};

  // The camera centre 0.3 m off (not on the sweep's grid around it) and the rotation 1 degree off.
  const Eigen::Vector3d true_centre = c.T_camera_lidar.inverse().translation();
  Eigen::Isometry3d start = c.T_camera_lidar;
  start.linear() = expSO3(Eigen::Vector3d(0.2, -1, 0.4).normalized() * kDegToRad) * start.linear();
  start.translation() = -(start.linear() * (true_centre + Eigen::Vector3d(0.25, -0.1, 0.15)));

  const std::vector<RotationCandidate> swept = sweepCentres(coarse, middle, fine, start);
  ASSERT_EQ(swept.size(), 3u);
  EXPECT_GE(swept[0].score, swept[2].score);
  const Eigen::Isometry3d& best = swept.front().T_camera_lidar;
  const double centre_error_m = (best.inverse().translation() - true_centre).norm();
  const double rotation_error_deg = rotationAngleDeg(best.rotation() * c.T_camera_lidar.rotation().transpose());
  std::printf("best swept centre %.1f cm, rotation %.2f deg from the truth\n", 100 * centre_error_m,
              rotation_error_deg);
  EXPECT_LT(centre_error_m, 0.15);
  EXPECT_LT(rotation_error_deg, 0.6);
  // The truth itself scores about as well: the sweep's best is the peak, not a better-scoring artefact.
  EXPECT_GT(swept.front().score, 0.9 * combinedScore(fine, c.T_camera_lidar));
  EXPECT_GT(swept.front().score, 10 * combinedScore(fine, start));
}

}  // namespace
}  // namespace raves
