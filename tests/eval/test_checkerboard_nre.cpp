// The checkerboard NRE: exact values on hand-made corners, the board found in simulated clouds where the
// manifest puts it, and the ground truth clearly better than a 1-degree rotation of it on real LCE-Calib frames.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "raves/core/error.hpp"
#include "raves/core/transform.hpp"
#include "raves/eval/checkerboard_evaluation.hpp"
#include "raves/eval/image_corners.hpp"
#include "raves/eval/rectangle_fit.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "raves/sim/simulation.hpp"
#include "test_support.hpp"

namespace raves {
namespace {

Eigen::Isometry3d rotatedAboutCamera(const Eigen::Isometry3d& T, const Eigen::Vector3d& axis, double deg) {
  Eigen::Isometry3d out = T;
  out.linear() = Eigen::AngleAxisd(deg * kDegToRad, axis.normalized()).toRotationMatrix() * T.rotation();
  out.translation() = Eigen::AngleAxisd(deg * kDegToRad, axis.normalized()).toRotationMatrix() * T.translation();
  return out;
}

TEST(CheckerboardSpec, ParsesAndRejects) {
  const CheckerboardSpec s = parseCheckerboardSpec("8x6:0.07");
  EXPECT_EQ(s.cols, 8);
  EXPECT_EQ(s.rows, 6);
  EXPECT_DOUBLE_EQ(s.square_m, 0.07);
  EXPECT_FALSE(s.board_size_m);
  EXPECT_EQ(parseBoardSize("0.767x0.626"), Eigen::Vector2d(0.767, 0.626));
  for (const char* bad : {"8x6", "8x6:", "8:0.07", "1x6:0.07", "8x6:-1", "8x6:0.07:1", "axb:0.1"})
    EXPECT_THROW(parseCheckerboardSpec(bad), InputError) << bad;
  EXPECT_THROW(parseBoardSize("1x"), InputError);
}

TEST(BoardReprojection, HandComputedErrors) {
  // A 3x2 grid at 2 m and 4 m depth (tilted board) seen by an undistorted pinhole at the LiDAR's origin.
  const PinholeCamera camera(640, 480, 500, 500, 320, 240);
  std::vector<Eigen::Vector3d> corners;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) corners.emplace_back(0.1 * c, 0.1 * r, c == 2 ? 4.0 : 2.0);
  std::vector<Eigen::Vector2d> image;
  for (const auto& p : corners) image.push_back(*camera.project(p) + Eigen::Vector2d(3.0, 4.0));  // 5 px off
  const auto e = boardReprojectionError(corners, image, 3, 2, camera, Eigen::Isometry3d::Identity());
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->mean_px, 5.0, 1e-9);
  EXPECT_NEAR(e->max_px, 5.0, 1e-9);
  // Weights d / d_max: four corners at ~2 m, two at ~4 m.
  double weighted = 0.0, d_max = 0.0;
  for (const auto& p : corners) d_max = std::max(d_max, p.norm());
  for (const auto& p : corners) weighted += p.norm() / d_max * 5.0;
  EXPECT_NEAR(e->nre_px, weighted / 6.0, 1e-9);
  // The image corners listed in the opposite order (board seen upside down) pair up the same way.
  std::vector<Eigen::Vector2d> reversed(image.rbegin(), image.rend());
  EXPECT_NEAR(boardReprojectionError(corners, reversed, 3, 2, camera, Eigen::Isometry3d::Identity())->mean_px, 5.0,
              1e-9);
}

TEST(RectangleFit, RecoversARotatedBoardFromScanLines) {
  // Horizontal scan lines 0.1 m apart across a 0.8 x 0.6 rectangle turned 30 degrees: only the line ends
  // touch its edges, none of its corners is sampled.
  const double angle = 30.0 * kDegToRad;
  const Eigen::Vector2d a(std::cos(angle), std::sin(angle)), b(-a.y(), a.x()), centre(1.0, -0.5);
  std::vector<Eigen::Vector2d> points;
  for (double y = -0.48; y < 0.5; y += 0.1)
    for (double x = -1; x <= 1; x += 0.005) {
      const Eigen::Vector2d p = centre + Eigen::Vector2d(x, y);
      const Eigen::Vector2d q = p - centre;
      if (std::abs(a.dot(q)) <= 0.4 && std::abs(b.dot(q)) <= 0.3) points.push_back(p);
    }
  for (const auto& size : {std::optional<Eigen::Vector2d>(), std::optional<Eigen::Vector2d>({0.8, 0.6})}) {
    const auto r = fitRectangle(points, size);
    ASSERT_TRUE(r);
    EXPECT_LT((r->centre - centre).norm(), 0.01);
    const Eigen::Vector2d long_side = r->size.x() > r->size.y() ? r->axis : Eigen::Vector2d(-r->axis.y(), r->axis.x());
    EXPECT_GT(std::abs(long_side.dot(a)), std::cos(1.0 * kDegToRad));
    EXPECT_NEAR(r->size.maxCoeff(), 0.8, 0.02);
    EXPECT_NEAR(r->size.minCoeff(), 0.6, 0.02);
  }
}

TEST(CheckerboardNre, SimulatedBoardsAreFoundWhereTheManifestPutsThem) {
  for (std::uint64_t seed : {1, 3}) {
    sim::SimulationOptions o;
    o.scene = sim::SceneKind::Indoor;
    o.checkerboard = true;
    // 128 beams: an upright board's top and bottom edges fall between the rings of sparser LiDARs (the
    // LCE-Calib rig tilts its board for that reason).
    o.lidar = sim::LidarKind::Os1_128;
    o.image_scale = 0.75;
    o.seed = seed;
    const sim::SimulatedCase c = sim::simulate(o);
    ASSERT_TRUE(c.checkerboard);
    CheckerboardSpec spec{c.checkerboard->inner_cols, c.checkerboard->inner_rows, c.checkerboard->square, {}};
    // The simulator's boards have a margin of 0.6 squares around the pattern.
    spec.board_size_m = Eigen::Vector2d(spec.cols + 2.2, spec.rows + 2.2) * spec.square_m;
    const CheckerboardEvaluation truth = evaluateCheckerboard(c.clouds[0], c.image, *c.camera, c.T_camera_lidar, spec);
    // Every found corner is near an exact one (the grid's order is ambiguous under flips).
    double worst = 0.0;
    for (const auto& p : truth.board.corners) {
      double nearest = 1e9;
      for (const auto& q : c.board_corners_lidar) nearest = std::min(nearest, (p - q).norm());
      worst = std::max(worst, nearest);
    }
    EXPECT_LT(worst, 0.03) << "seed " << seed;
    const double rotated = boardReprojectionError(truth.board.corners, truth.image_corners, spec.cols, spec.rows,
                                                  *c.camera, rotatedAboutCamera(c.T_camera_lidar, {1, 1, 0}, 1.0))
                               ->nre_px;
    std::cout << "seed " << seed << ": corners within " << worst * 100 << " cm; NRE ground truth "
              << truth.reprojection.nre_px << " px, rotated 1 deg " << rotated << " px\n";
    EXPECT_LT(truth.reprojection.nre_px, 0.5 * rotated) << "seed " << seed;
  }
}

TEST(CheckerboardNre, LceCalibGroundTruthBeatsOneDegreeOff) {
  RAVES_REQUIRE_SHARED_DATA(data);
  const auto cases = nlohmann::json::parse(std::ifstream(data / "cases.json"))["cases"];
  int frames = 0;
  double truth_sum = 0.0, off_sum[3] = {0.0, 0.0, 0.0};
  for (const auto& entry : cases) {
    if (!entry.contains("checkerboard")) continue;
    const auto& geometry = entry["checkerboard"];
    CheckerboardSpec spec{geometry["inner_corners"][0], geometry["inner_corners"][1], geometry["square_m"], {}};
    spec.board_size_m = Eigen::Vector2d(geometry["board_size_m"][0], geometry["board_size_m"][1]);
    const PointCloud cloud = readPointCloud(data / entry["lidar"].get<std::string>());
    const ImageU8 image = readImage(data / entry["image"].get<std::string>());
    const auto camera = cameraFromJsonText(entry["camera"].dump());
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = entry["T_camera_lidar"][r][c];
    const Eigen::Isometry3d truth(m);
    // Corners and board are found once; the board found does not depend on the extrinsic that seeds it.
    const auto corners = detectCheckerboardCorners(image, spec.cols, spec.rows);
    if (!corners) continue;  // board out of view or blurred
    ++frames;
    const BoardInCloud board = locateBoard(cloud, *corners, *camera, truth, spec);
    const auto nreOf = [&](const Eigen::Isometry3d& T) {
      return boardReprojectionError(board.corners, *corners, spec.cols, spec.rows, *camera, T)->nre_px;
    };
    const double nre = nreOf(truth);
    truth_sum += nre;
    for (int k = 0; k < 3; ++k) {
      const double off = nreOf(rotatedAboutCamera(truth, Eigen::Vector3d::Unit(k), 1.0));
      off_sum[k] += off;
      std::cout << entry["id"].get<std::string>() << ": NRE ground truth " << nre << " px, rotated 1 deg about camera "
                << "xyz"[k] << ": " << off << " px\n";
      // A roll about the optical axis barely moves a board near the image centre (it is compared on average).
      if (k < 2) {
        EXPECT_LT(nre, 0.5 * off) << entry["id"] << " axis " << k;
      }
    }
  }
  for (int k = 0; k < 3; ++k) EXPECT_LT(truth_sum, off_sum[k]) << "mean over the frames, axis " << k;
  EXPECT_GE(frames, 5);
}

}  // namespace
}  // namespace raves
