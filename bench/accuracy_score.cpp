// How sharply the verification score singles out the ground truth of each real pair: the held-out alignment at
// the truth against poses drawn at fixed offsets from it (rotations about random axes through the camera centre,
// camera-centre shifts in random directions). Where many offset poses score as well as the truth, no search can
// find it by that score: this separates the score's limits from the search's.
// Usage: accuracy_score [--data DIR] [--samples N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "raves/calib/calibrate.hpp"
#include "raves/calib/pair_evidence.hpp"
#include "raves/core/transform.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "real_pairs.hpp"

using namespace raves;

namespace {

struct Offset {
  double degrees, metres;
};
const std::vector<Offset> kOffsets{{1, 0}, {2, 0}, {5, 0}, {10, 0}, {20, 0}, {0, 0.1}, {0, 0.2}, {0, 0.4}, {2, 0.2}, {10, 0.5}};

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// The truth turned about its camera centre and its camera centre moved, by `offset` in random directions.
Eigen::Isometry3d offsetPose(const Eigen::Isometry3d& truth, const Offset& offset, std::mt19937& rng) {
  Vector6d delta;
  delta << randomUnit(rng) * offset.degrees * kDegToRad, randomUnit(rng) * offset.metres;
  return perturbLeft(truth, delta);
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = RAVES_SHARED_DATA_DIR;
  int samples = 40;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--data")) data = argv[++i];
    else if (!std::strcmp(argv[i], "--samples")) samples = std::max(1, std::atoi(argv[++i]));
  }
  const auto pairs = bench::realPairs(data);
  if (pairs.empty()) {
    std::printf("no cases.json under %s: nothing to measure\n", data.c_str());
    return 0;
  }
  std::printf("held-out alignment at the truth, and how many of %d poses at each offset score at least as well\n",
              samples);
  std::printf("%-28s %8s %8s", "pair", "truth", "visible");
  for (const Offset& o : kOffsets) std::printf("  %2.0fdeg/%2.0fcm", o.degrees, 100 * o.metres);
  std::printf("\n");
  std::vector<int> singled_out(kOffsets.size(), 0);
  const CalibrationOptions defaults;
  for (const bench::RealPair& pair : pairs) {
    const auto camera = cameraFromJsonText(pair.camera.dump(), pair.id);
    const ImageU8 image = readImage(pair.image);
    const PairEvidence evidence(rangeFiltered(readPointCloud(pair.cloud), defaults.min_range_m, defaults.max_range_m),
                                image, *camera);
    const std::vector<ScoredEdges> held_out{{&evidence.held_out_sample, &evidence.scorers.fine}};
    const Eigen::Isometry3d& truth = pair.T_camera_lidar;
    const double at_truth = combinedScore(held_out, truth);
    std::printf("%-28s %8.4f %8.3f", pair.id.c_str(), at_truth, combinedVisibleFraction(held_out, truth));
    std::mt19937 rng(7);
    for (std::size_t k = 0; k < kOffsets.size(); ++k) {
      int as_good = 0;
      for (int s = 0; s < samples; ++s) as_good += combinedScore(held_out, offsetPose(truth, kOffsets[k], rng)) >= at_truth;
      std::printf("  %10d", as_good);
      singled_out[k] += as_good * 10 <= samples;
    }
    std::printf("\n");
  }
  std::printf("%-46s", "pairs where at most 1 in 10 score as well:");
  for (int n : singled_out) std::printf("  %7d/%zu", n, pairs.size());
  std::printf("\n");
}
