#include "raves/eval/checkerboard_evaluation.hpp"

#include <opencv2/imgproc.hpp>

#include "raves/core/error.hpp"
#include "raves/eval/image_corners.hpp"
#include "raves/render/projection.hpp"

namespace raves {

namespace {

// The image board's inner-corner hull grown about its centre: 1.3 stays inside the printed margin of usual
// boards, so the seeds are board points even when the extrinsic is off by a degree or two.
constexpr double kSeedGrowth = 1.3;

}  // namespace

BoardInCloud locateBoard(const PointCloud& cloud, const std::vector<Eigen::Vector2d>& image_corners,
                         const CameraModel& camera, const Eigen::Isometry3d& T_camera_lidar,
                         const CheckerboardSpec& spec) {
  std::vector<cv::Point2f> corners, hull;
  cv::Point2f centre(0, 0);
  for (const auto& c : image_corners) {
    corners.emplace_back(float(c.x()), float(c.y()));
    centre += corners.back();
  }
  centre *= 1.0f / float(corners.size());
  cv::convexHull(corners, hull);
  for (auto& h : hull) h = centre + float(kSeedGrowth) * (h - centre);

  const ProjectedCloud projected = projectCloud(cloud, camera, T_camera_lidar);
  std::vector<std::size_t> seeds;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (projected.visible(i) && cv::pointPolygonTest(hull, cv::Point2f(projected.pixel[i].x(), projected.pixel[i].y()),
                                                     false) > 0)
      seeds.push_back(i);
  const auto board = findBoardInCloud(cloud, seeds, spec);
  if (!board)
    throw InputError("--cloud", "no board-sized plane among the " + std::to_string(seeds.size()) +
                                    " points that project onto the image's checkerboard");
  return *board;
}

CheckerboardEvaluation evaluateCheckerboard(const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
                                            const Eigen::Isometry3d& T_camera_lidar, const CheckerboardSpec& spec) {
  CheckerboardEvaluation result;
  auto corners = detectCheckerboardCorners(image, spec.cols, spec.rows);
  if (!corners)
    throw InputError("--image", "no " + std::to_string(spec.cols) + "x" + std::to_string(spec.rows) +
                                    " inner-corner checkerboard found");
  result.image_corners = std::move(*corners);
  result.board = locateBoard(cloud, result.image_corners, camera, T_camera_lidar, spec);
  auto reprojection =
      boardReprojectionError(result.board.corners, result.image_corners, spec.cols, spec.rows, camera, T_camera_lidar);
  if (!reprojection) throw InputError("--extrinsic", "the board's corners do not project into the camera");
  result.reprojection = std::move(*reprojection);
  return result;
}

}  // namespace raves
