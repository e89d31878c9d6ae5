// The edge-alignment score on hand-made image edges: which points the image sees, and how position and
// orientation count.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raves/calib/alignment_score.hpp"
#include "raves/core/transform.hpp"
#include "raves/features/image_edges.hpp"

namespace raves {
namespace {

EdgeCloud cloudOf(const std::vector<Eigen::Vector3f>& points,
                  const Eigen::Vector3f& direction = Eigen::Vector3f::Zero()) {
  EdgeCloud edges;
  edges.points = points;
  edges.directions.assign(points.size(), direction);
  return edges;
}

// An image whose only edge is the vertical line x = 320 (its gradient points along +x).
ImageEdges verticalLine() {
  ImageEdges edges;
  edges.width = 640;
  edges.height = 480;
  for (int y = 0; y < 480; ++y)
    edges.pixels.push_back({Eigen::Vector2f(320, float(y)), Eigen::Vector2f(1, 0), 1.0f, 320, y});
  return edges;
}

const PinholeCamera& pinhole() {
  static const PinholeCamera camera(640, 480, 500, 500, 320, 240);
  return camera;
}

TEST(AlignmentScore, CountsOnlyThePointsTheImageSees) {
  const AlignmentScorer scorer(verticalLine(), pinhole(), 1.0, 2.0);
  // In view (on the axis, 11 degrees off), behind the camera, and 79 degrees off the axis.
  const EdgeCloud edges = cloudOf({{0, 0, 5}, {1, 0, 5}, {0, 0, -5}, {5, 0, 1}});
  EXPECT_DOUBLE_EQ(scorer.visibleFraction(edges, Eigen::Isometry3d::Identity()), 0.5);
}

TEST(AlignmentScore, AFisheyeSeesBeyondNinetyDegreesOffItsAxis) {
  // 135 degrees off the axis at the image corners, 95.5 at the middles of the sides.
  const FisheyeCamera fisheye(1000, 1000, 300, 300, 500, 500);
  ImageEdges none;
  none.width = none.height = 1000;
  const AlignmentScorer scorer(none, fisheye, 1.0, 2.0);
  const double a = 100 * kDegToRad;
  const double diagonal = 45 * kDegToRad;
  const Eigen::Vector3f towards_corner(float(std::sin(a) * std::cos(diagonal)), float(std::sin(a) * std::sin(diagonal)),
                                       float(std::cos(a)));
  const Eigen::Vector3f towards_side(float(std::sin(a)), 0.0f, float(std::cos(a)));
  const EdgeCloud edges = cloudOf({5 * towards_corner, 5 * towards_side, {0, 0, -5}});
  EXPECT_NEAR(scorer.visibleFraction(edges, Eigen::Isometry3d::Identity()), 1.0 / 3.0, 1e-12);
}

TEST(AlignmentScore, RewardsPointsOnAnEdgeOfTheirOwnOrientation) {
  const AlignmentScorer scorer(verticalLine(), pinhole(), 1.0, 2.0);
  const Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3f> on_line, beside;
  for (int k = -10; k <= 10; ++k) {
    on_line.emplace_back(0.0f, 0.15f * float(k), 5.0f);  // onto x = 320
    beside.emplace_back(1.0f, 0.15f * float(k), 5.0f);   // 100 px to the right
  }
  const double along = scorer.score(cloudOf(on_line, {0, 1, 0}), T);
  const double across = scorer.score(cloudOf(on_line, {1, 0, 0}), T);
  const double unknown = scorer.score(cloudOf(on_line), T);
  const double away = scorer.score(cloudOf(beside, {0, 1, 0}), T);
  EXPECT_GT(along, 0.25);
  EXPECT_GT(unknown, 0.25);  // points without a direction score on the edges of every orientation
  EXPECT_NEAR(across, 0.0, 0.02);
  EXPECT_NEAR(away, 0.0, 0.02);
  // Points out of view count zero: half the points out of view halve the score.
  std::vector<Eigen::Vector3f> half_hidden = on_line;
  for (const auto& p : on_line) half_hidden.push_back(-p);
  EXPECT_NEAR(scorer.score(cloudOf(half_hidden, {0, 1, 0}), T), along / 2, 1e-12);
}

// Lines every 40 px both ways: most pixels lie near an edge of some orientation.
ImageEdges grid() {
  ImageEdges edges;
  edges.width = 640;
  edges.height = 480;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      if (x % 40 == 0) edges.pixels.push_back({Eigen::Vector2f(float(x), float(y)), Eigen::Vector2f(1, 0), 1.0f, x, y});
      if (y % 40 == 0) edges.pixels.push_back({Eigen::Vector2f(float(x), float(y)), Eigen::Vector2f(0, 1), 1.0f, x, y});
    }
  return edges;
}

// 20000 edge points all around, two in three with a direction.
EdgeCloud pointsAllAround(std::mt19937& rng) {
  std::normal_distribution<float> normal;
  std::uniform_real_distribution<float> range(1.0f, 30.0f);
  EdgeCloud all;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3f bearing = Eigen::Vector3f(normal(rng), normal(rng), normal(rng)).normalized();
    all.points.push_back(range(rng) * bearing);
    const Eigen::Vector3f direction = Eigen::Vector3f(normal(rng), normal(rng), normal(rng)).normalized();
    all.directions.push_back(i % 3 ? direction : Eigen::Vector3f::Zero());
  }
  return all;
}

// For five random optical axes and two camera centres: the points that may image along the axis, twelve rolls
// about it (T_camera_lidar's rotations) and each roll's score over all the points.
template <class Check>
void forRollsAboutRandomAxes(const AlignmentScorer& scorer, Check check) {
  std::mt19937 rng(3);
  const EdgeCloud all = pointsAllAround(rng);
  std::normal_distribution<double> normal;
  const std::vector<Eigen::Vector3d> centres{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.4, -0.3, 0.2)};
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    for (const Eigen::Vector3d& centre : centres) {
      const EdgeCloud in_view = scorer.mayImage(all, axis, centre);
      std::vector<Eigen::Matrix3d> rolls;
      std::vector<double> every;
      for (int roll = 0; roll < 12; ++roll) {
        const Eigen::Matrix3d R_lidar_camera =
            Eigen::AngleAxisd(roll * 0.5, axis).toRotationMatrix() *
            Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
        rolls.push_back(R_lidar_camera.transpose());
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = rolls.back();
        T.translation() = -(T.linear() * centre);
        every.push_back(scorer.score(all, T));
        EXPECT_NE(every.back(), 0.0);
      }
      check(all, in_view, scorer.scoreRolls(in_view, rolls, centre, all.size()), every);
    }
  }
}

TEST(AlignmentScore, ThePointsThatMayImageScoreExactlyAsAllDoAtEveryRollAboutTheAxis) {
  const AlignmentScorer scorer(grid(), pinhole(), 1.0, 2.0);
  forRollsAboutRandomAxes(scorer, [](const EdgeCloud& all, const EdgeCloud& in_view, const std::vector<double>& rolls,
                                     const std::vector<double>& every) {
    EXPECT_LT(in_view.size(), all.size() / 3);  // a 77 x 62 degree view sees a small part of the sphere
    ASSERT_EQ(rolls.size(), every.size());
    for (std::size_t k = 0; k < rolls.size(); ++k) EXPECT_EQ(rolls[k], every[k]);
  });
}

TEST(AlignmentScore, AFisheyesRollsScoreAsEachAloneWithTheAngleOffTheAxisFoundOnce) {
  const FisheyeCamera fisheye(1000, 1000, 300, 300, 500, 500, {0.02, -0.01, 0.003, -0.0005});
  const AlignmentScorer scorer(grid(), fisheye, 1.0, 2.0);
  forRollsAboutRandomAxes(scorer, [](const EdgeCloud& all, const EdgeCloud& in_view, const std::vector<double>& rolls,
                                     const std::vector<double>& every) {
    EXPECT_GT(in_view.size(), all.size() / 3);  // 135 degrees off the axis in the corners
    ASSERT_EQ(rolls.size(), every.size());
    // The same sums but for rounding, which may move a point or two into the next pixel.
    for (std::size_t k = 0; k < rolls.size(); ++k) EXPECT_NEAR(rolls[k], every[k], 3.0 / double(all.size()));
  });
}

}  // namespace
}  // namespace raves
