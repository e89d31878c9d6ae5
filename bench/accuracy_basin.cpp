// The refinement's basin on simulated cases: starting from the ground truth rotated by a given angle (about a
// random axis) and shifted by a given distance, where does the edge refinement end? Prints the final rotation
// and translation errors per start offset, over several seeds.
// Usage: accuracy_basin [FIRST_SEED] [COUNT] [--lidar livox-avia|vlp16|hdl64|os1-128] [--features depth|intensity|both]
//        [--start-level L] (0: full resolution only) [--fine-radii R1,R2,...] (px at 1000 px width)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "raves/calib/lidar_edges.hpp"
#include "raves/calib/refine_edges.hpp"
#include "raves/calib/rotation_search.hpp"
#include "raves/calib/edge_pyramid.hpp"
#include "random_mounting_case.hpp"

using namespace raves;

int main(int argc, char** argv) {
  const int first = argc > 1 ? std::atoi(argv[1]) : 3000;
  const int count = argc > 2 ? std::atoi(argv[2]) : 3;
  sim::LidarKind lidar = sim::LidarKind::LivoxAvia;
  std::string features = "both";
  EdgeRefinementOptions refine;
  bool polish = true;
  for (int i = 3; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (has_value && !std::strcmp(argv[i], "--lidar")) lidar = sim::parseLidarKind(argv[i + 1]);
    if (has_value && !std::strcmp(argv[i], "--features")) features = argv[i + 1];
    if (has_value && !std::strcmp(argv[i], "--start-level")) refine.start_level = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--no-polish")) polish = false;
    if (has_value && !std::strcmp(argv[i], "--fine-radii")) {
      refine.fine_radii_px.clear();
      for (char* r = std::strtok(argv[i + 1], ","); r; r = std::strtok(nullptr, ",")) refine.fine_radii_px.push_back(std::atof(r));
    }
  }
  const double offsets[][2] = {{0, 0}, {0.5, 0.02}, {1, 0.05}, {2, 0.1}, {4, 0.2}, {8, 0.4}};
  std::printf("%-6s %-16s %8s %8s %9s %9s %6s\n", "seed", "scene", "start_deg", "start_cm", "rot_deg", "trans_cm",
              "edges");
  for (int seed = first; seed < first + count; ++seed) {
    const sim::SimulatedCase c = bench::randomMountingCase(seed, lidar);
    const LidarEdges edges = extractLidarEdges(c.clouds.front());
    std::vector<EdgeGroup> groups;
    if (features != "intensity") {
      groups.push_back({&edges.depth, FeatureKind::DepthEdge});
      groups.push_back({&edges.ring, FeatureKind::DepthEdge});
    }
    if (features != "depth") groups.push_back({&edges.intensity, FeatureKind::IntensityLine});
    const EdgePyramid pyramid(c.image, *c.camera);
    const double f = c.camera->project({std::tan(0.01), 0.0, 1.0})->x() - c.camera->project({0.0, 0.0, 1.0})->x();
    const double sigmas[] = {2.0, 1.0, 0.5, 0.25};
    std::vector<AlignmentScorer> scorers;
    for (double sd : sigmas) {
      const double scale = std::min(1.0, 1200.0 * sd / 0.25 / 4 / c.camera->width());
      scorers.emplace_back(pyramid.finest().edges, *c.camera, scale, std::max(1.0, sd * kDegToRad * f / 0.01 * scale));
    }
    std::mt19937 rng(seed);
    std::normal_distribution<double> n;
    for (const auto& off : offsets) {
      Eigen::Isometry3d start = c.T_camera_lidar;
      start.linear() = expSO3(Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * off[0] * kDegToRad) *
                       start.rotation();
      start.translation() += Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * off[1];
      if (polish) {
        const EdgeCloud all = edges.all();
        RotationCandidate c0{start, 0.0};
        for (std::size_t k = 0; k < scorers.size(); ++k) {
          c0 = polishCandidate(all, scorers[k], c0, sigmas[k], sigmas[k] / 4, false);
        }
        start = c0.T_camera_lidar;
      }
      const OptimisationResult r =
          refineWithEdges(groups, {}, pyramid, start, refine);
      std::printf("%-6d %-16s %8.1f %8.1f %9.3f %9.1f %6zu\n", seed, sim::sceneKindName(c.options.scene).c_str(), off[0],
                  100 * off[1],
                  rotationAngleDeg(r.T_camera_lidar.rotation() * c.T_camera_lidar.rotation().transpose()),
                  100 * (r.T_camera_lidar.translation() - c.T_camera_lidar.translation()).norm(), r.active);
      std::fflush(stdout);
    }
  }
  return 0;
}
