// Where the first estimate lands on simulated cases with random mountings: for each seed, the candidates of
// the no-prior search (or of the search around a guess 20 deg / 0.5 m off with --guess) with their rotation
// errors and scores, and the score the ground truth itself gets (with its translation and with none).
// Usage: accuracy_search [FIRST_SEED] [COUNT] [--lidar livox-avia|vlp16|hdl64|os1-128] [--guess]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "raves/calib/first_estimate.hpp"
#include "raves/calib/lidar_edges.hpp"
#include "raves/core/transform.hpp"
#include "raves/features/image_edges.hpp"
#include "random_mounting_case.hpp"

using namespace raves;

int main(int argc, char** argv) {
  const int first = argc > 1 ? std::atoi(argv[1]) : 5000;
  const int count = argc > 2 ? std::atoi(argv[2]) : 6;
  sim::LidarKind lidar = sim::LidarKind::LivoxAvia;
  bool guess = false;
  for (int i = 3; i < argc; ++i) {
    if (i + 1 < argc && !std::strcmp(argv[i], "--lidar")) lidar = sim::parseLidarKind(argv[i + 1]);
    if (!std::strcmp(argv[i], "--guess")) guess = true;
  }
  for (int seed = first; seed < first + count; ++seed) {
    const sim::SimulatedCase c = bench::randomMountingCase(seed, lidar);
    const Eigen::Isometry3d& truth = c.T_camera_lidar;
    const LidarEdges edges = extractLidarEdges(c.clouds.front());
    const EdgeCloud all = edges.all();
    const ImageEdges image_edges = detectImageEdges(c.image);
    FirstEstimateOptions options;
    if (guess) {
      std::mt19937 rng(seed);
      std::normal_distribution<double> n;
      Eigen::Isometry3d g = truth;
      g.linear() = expSO3(Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * 20 * kDegToRad) * truth.rotation();
      g.translation() += Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * 0.5;
      options.initial = g;
    }
    const SearchScorers scorers(image_edges, *c.camera);
    const std::vector<LineDirection> vanishing = vanishingDirections(vanishingSegments(c.image), *c.camera);
    for (const auto& v : vanishing) {
      // How close the truth maps the nearest LiDAR edge direction onto this vanishing direction.
      double best = 90;
      for (const auto& l : edgeDirections(all.directions))
        best = std::min(best, std::acos(std::min(1.0, std::abs(v.direction.dot(truth.rotation() * l.direction)))) / kDegToRad);
      std::printf("  vanishing direction support %.0f: %.2f deg from a LiDAR edge direction under the truth\n",
                  v.support, best);
    }
    Eigen::Isometry3d truth_no_t = truth;
    truth_no_t.translation().setZero();
    const EdgeCloud sample = subsampled(all, 600);
    std::printf("seed %d %s: |t| %.2f m, %zu depth + %zu ring + %zu intensity edges; truth scores coarse %.4f (t=0: %.4f)\n",
                seed, sim::sceneKindName(c.options.scene).c_str(), truth.translation().norm(), edges.depth.size(),
                edges.ring.size(), edges.intensity.size(), scorers.coarse.score(sample, truth), scorers.coarse.score(sample, truth_no_t));
    const auto candidates = findFirstEstimates(all, vanishing, scorers, options);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const auto& T = candidates[i].T_camera_lidar;
      std::printf("  %2zu score %.4f rot_err %7.2f deg trans_err %5.1f cm\n", i, candidates[i].score,
                  rotationAngleDeg(T.rotation() * truth.rotation().transpose()),
                  100 * (T.translation() - truth.translation()).norm());
    }
    std::fflush(stdout);
  }
  return 0;
}
