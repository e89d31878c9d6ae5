// Geometry agrees between the sensors under the ground truth: LiDAR points at depth discontinuities,
// projected with T_camera_lidar, fall on image edges (gradient maxima) in noise-free renders.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "raves/core/opencv_bridge.hpp"
#include "raves/core/transform.hpp"
#include "raves/sim/simulation.hpp"

namespace raves::sim {
namespace {

// Fraction of depth-discontinuity points whose projection under `T_camera_lidar` lies within one pixel of
// a maximum of the horizontal image gradient along its row (a real edge: above 40 grey levels). The spinning LiDAR
// crosses silhouettes along its rows, so the horizontal gradient is the one that marks them.
double edgeAgreement(const SimulatedCase& c, const Eigen::Isometry3d& T_camera_lidar, int* tested) {
  const PointCloud& cloud = c.clouds[0];
  cv::Mat grey, gx;
  cv::cvtColor(asMat(c.image), grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(grey, CV_32F);
  cv::Sobel(grey, gx, CV_32F, 1, 0, 3);
  const double column_dt = 1.0 / (c.lidar.columns_per_revolution * c.lidar.rotation_hz);
  int total = 0, on_edge = 0;
  // Points are in firing order; neighbours in a ring are one column apart. The nearer point of a jump is on
  // the silhouette of the foreground object (the farther one may be hidden from the camera by parallax).
  std::vector<std::ptrdiff_t> previous(c.lidar.beams, -1);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const std::ptrdiff_t j = previous[cloud.ring[i]];
    previous[cloud.ring[i]] = std::ptrdiff_t(i);
    if (j < 0 || std::abs(cloud.time[i] - cloud.time[std::size_t(j)] - column_dt) > 1e-9) continue;
    const float ri = cloud.points[i].norm(), rj = cloud.points[std::size_t(j)].norm();
    if (std::max(ri, rj) < 1.25f * std::min(ri, rj) + 0.3f) continue;
    const Eigen::Vector3d p = T_camera_lidar * cloud.points[ri < rj ? i : std::size_t(j)].cast<double>();
    if (p.z() < 1.0) continue;
    const auto px = c.camera->project(p);
    if (!px || !c.camera->inImage(*px, 6)) continue;
    ++total;
    // Nearest local maximum of |gx| along the row that is a real edge (not flat shading).
    const int y = int(std::lround(px->y())), x0 = int(std::lround(px->x()));
    double nearest = 1e9;
    for (int x = x0 - 4; x <= x0 + 4; ++x) {
      const float g = std::abs(gx.at<float>(y, x));
      if (g > 40 && g >= std::abs(gx.at<float>(y, x - 1)) && g >= std::abs(gx.at<float>(y, x + 1)))
        nearest = std::min(nearest, std::abs(x - px->x()));
    }
    on_edge += nearest <= 1.0;
  }
  *tested = total;
  return total ? double(on_edge) / total : 0.0;
}

SimulatedCase noiseFreeCase(SceneKind scene, std::uint64_t seed) {
  SimulationOptions o;
  o.scene = scene;
  o.lidar = LidarKind::Vlp16;
  o.camera = CameraKind::Pinhole;
  o.image_width = 320;  // 0.25 deg per pixel, just above the VLP-16's 0.2 deg azimuth step
  o.seed = seed;
  o.noiseFree();
  return simulate(o);
}

TEST(DepthEdges, ProjectedDiscontinuitiesLieOnImageGradientMaxima) {
  for (auto [scene, seed] : {std::pair{SceneKind::Outdoor, 1}, {SceneKind::Indoor, 2}}) {
    const SimulatedCase c = noiseFreeCase(scene, seed);
    int tested = 0;
    const double fraction = edgeAgreement(c, c.T_camera_lidar, &tested);
    EXPECT_GT(tested, 20) << sceneKindName(scene);
    EXPECT_GT(fraction, 0.6) << sceneKindName(scene) << ": " << tested << " discontinuities";
    // Control: one degree of yaw error (4 px) breaks the agreement, so the measure is not trivially met.
    const Eigen::Isometry3d wrong = Eigen::AngleAxisd(1.0 * kDegToRad, Eigen::Vector3d::UnitY()) * c.T_camera_lidar;
    EXPECT_LT(edgeAgreement(c, wrong, &tested), fraction - 0.3) << sceneKindName(scene);
  }
}

}  // namespace
}  // namespace raves::sim
