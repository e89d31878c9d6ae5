// The board corners in the manifest are where the image shows them: OpenCV's detector finds them within
// half a pixel in noise-free renders, with the lens distortion of the camera model.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"
#include "raves/sim/simulation.hpp"

namespace raves::sim {
namespace {

TEST(Checkerboard, CornersMatchTheRenderedImage) {
  int detected = 0;
  for (std::uint64_t seed : {1, 3, 4}) {
    SimulationOptions o;
    o.scene = seed == 4 ? SceneKind::Outdoor : SceneKind::Indoor;
    o.checkerboard = true;
    o.lidar = LidarKind::Vlp16;
    o.camera = CameraKind::Pinhole;
    o.image_scale = 0.75;
    o.seed = seed;
    o.noiseFree();
    const SimulatedCase c = simulate(o);
    ASSERT_TRUE(c.checkerboard);
    const auto& board = *c.checkerboard;
    ASSERT_EQ(c.board_corners_pixel.size(), std::size_t(board.inner_cols * board.inner_rows));
    cv::Mat grey;
    cv::cvtColor(asMat(c.image), grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2f> found;
    if (!cv::findChessboardCornersSB(grey, cv::Size(board.inner_cols, board.inner_rows), found, cv::CALIB_CB_ACCURACY)) {
      ADD_FAILURE() << "board not detected for seed " << seed;
      continue;
    }
    ++detected;
    double worst = 0;
    for (const Eigen::Vector2d& truth : c.board_corners_pixel) {
      ASSERT_TRUE(truth.allFinite());
      double nearest = 1e9;
      for (const cv::Point2f& p : found) nearest = std::min(nearest, std::hypot(p.x - truth.x(), p.y - truth.y()));
      worst = std::max(worst, nearest);
    }
    EXPECT_LT(worst, 0.5) << "seed " << seed;
    // The LiDAR sees the board too (it is placed where the fields of view overlap).
    int on_board = 0;
    const Eigen::Vector3d a = c.board_corners_lidar.front(), b = c.board_corners_lidar.back();
    const Eigen::Vector3d centre = 0.5 * (a + b);
    for (const auto& p : c.clouds[0].points) on_board += (p.cast<double>() - centre).norm() < 0.3;
    EXPECT_GT(on_board, 10) << "seed " << seed;
  }
  EXPECT_EQ(detected, 3);
}

}  // namespace
}  // namespace raves::sim
