// How well each kind of LiDAR edge lands on image edges at the ground truth: the share of each kind's points in
// view that project within 2 px of an image edge pixel, against the chance level (the share of all pixels within
// 2 px of one). Unlike a calibration's outcome this does not flip with small changes: it measures the features
// themselves. On single spinning sweeps (simulated, seeds in turn over the scenes) and on the real pairs.
// Usage: accuracy_edges [--data DIR] [--seeds FIRST COUNT] [--no-real]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "raves/calib/calibrate.hpp"
#include "raves/calib/pair_evidence.hpp"
#include "raves/features/image_edges.hpp"
#include "raves/features/ring_edges.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "random_mounting_case.hpp"
#include "real_pairs.hpp"

using namespace raves;

namespace {

constexpr float kNearPx = 2.0f;

struct Share {
  int near = 0, in_view = 0;
  double of() const { return in_view > 0 ? double(near) / in_view : 0.0; }
};

class NearEdges {
 public:
  NearEdges(const ImageEdges& edges, const CameraModel& camera, const Eigen::Isometry3d& T)
      : map_(edgeDistanceTransform(edges)), camera_(camera), T_(T) {}

  double chance() const {
    std::size_t near = 0;
    for (int y = 0; y < map_.distance.height; ++y)
      for (int x = 0; x < map_.distance.width; ++x) near += map_.distance.at(x, y) <= kNearPx;
    return double(near) / (double(map_.distance.width) * map_.distance.height);
  }

  void add(const Eigen::Vector3f& point, Share& share) const {
    const Eigen::Vector3d p = T_ * point.cast<double>();
    if (p.z() <= 0.1) return;
    const auto px = camera_.project(p);
    if (!px || !camera_.inImage(*px)) return;
    const int x = int(px->x() + 0.5), y = int(px->y() + 0.5);
    if (!map_.distance.contains(x, y)) return;
    ++share.in_view;
    share.near += map_.distance.at(x, y) <= kNearPx;
  }

 private:
  EdgeDistanceMap map_;
  const CameraModel& camera_;
  Eigen::Isometry3d T_;
};

struct Row {
  std::string name;
  double chance = 0.0;
  Share discontinuities, creases, intensity_steps, planes;
};

Row measure(const std::string& name, const PointCloud& cloud, const ImageU8& image, const CameraModel& camera,
            const Eigen::Isometry3d& truth) {
  const CalibrationOptions defaults;
  const PairEvidence evidence(rangeFiltered(cloud, defaults.min_range_m, defaults.max_range_m), image, camera);
  const NearEdges near(evidence.pyramid.finest().edges, *evidence.pyramid.finest().camera, truth);
  Row row{name, near.chance(), {}, {}, {}, {}};
  // The ring edges split by kind, with the intensity steps a neighbouring ring repeats (which have a direction).
  RingEdgeOptions with_steps;
  with_steps.intensity_changes = true;
  for (const EdgePoint3D& e : extractRingEdges(evidence.cloud, with_steps).edges) {
    if (e.kind == EdgeKind::IntensityChange && !e.hasDirection()) continue;
    near.add(e.point, e.kind == EdgeKind::DepthDiscontinuity ? row.discontinuities
                      : e.kind == EdgeKind::NormalChange     ? row.creases
                                                             : row.intensity_steps);
  }
  for (const Eigen::Vector3f& p : evidence.edges_by_kind.depth.points) near.add(p, row.planes);
  return row;
}

void printShare(const Share& s, double chance) {
  if (s.in_view == 0) std::printf("  %16s", "-");
  else std::printf("  %5d %4.0f%% %4.1fx", s.in_view, 100 * s.of(), chance > 0 ? s.of() / chance : 0.0);
}

void printRow(const Row& r) {
  std::printf("%-40s %6.1f%%", r.name.c_str(), 100 * r.chance);
  for (const Share* s : {&r.discontinuities, &r.creases, &r.intensity_steps, &r.planes}) printShare(*s, r.chance);
  std::printf("\n");
  std::fflush(stdout);
}

// Median over the rows that have the kind of its share's lift over chance.
double medianLift(const std::vector<Row>& rows, Share Row::*kind) {
  std::vector<double> lifts;
  for (const Row& r : rows)
    if ((r.*kind).in_view > 0 && r.chance > 0) lifts.push_back((r.*kind).of() / r.chance);
  if (lifts.empty()) return 0.0;
  std::sort(lifts.begin(), lifts.end());
  return lifts[lifts.size() / 2];
}

void summarise(const char* label, const std::vector<Row>& rows) {
  if (rows.empty()) return;
  std::printf("%-40s %7s", label, "");
  for (auto kind : {&Row::discontinuities, &Row::creases, &Row::intensity_steps, &Row::planes})
    std::printf("  %15.1fx", medianLift(rows, kind));
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = RAVES_SHARED_DATA_DIR;
  int first_seed = 7100, seed_count = 9;
  bool real = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if (!std::strcmp(argv[i], "--seeds") && i + 2 < argc) {
      first_seed = std::atoi(argv[++i]);
      seed_count = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--no-real")) real = false;
  }
  std::printf("LiDAR edge points in view at the ground truth, and the share of them within %.0f px of an image edge "
              "(and that share over the chance level)\n",
              kNearPx);
  std::printf("%-40s %7s  %16s  %16s  %16s  %16s\n", "case", "chance", "discontinuities", "creases",
              "intensity steps", "plane lines");
  std::vector<Row> simulated, real_rows;
  const sim::LidarKind spinning[] = {sim::LidarKind::Vlp16, sim::LidarKind::Hdl64, sim::LidarKind::Os1_128};
  for (int k = 0; k < seed_count; ++k) {
    const int seed = first_seed + k;
    const sim::LidarKind lidar = spinning[(k / 3) % 3];
    const sim::SimulatedCase c = bench::randomMountingCase(seed, lidar);
    simulated.push_back(measure("sim-" + std::to_string(seed) + "-" + sim::lidarKindName(lidar), c.clouds.front(),
                                c.image, *c.camera, c.T_camera_lidar));
    printRow(simulated.back());
  }
  if (real)
    for (const bench::RealPair& pair : bench::realPairs(data)) {
      const auto camera = cameraFromJsonText(pair.camera.dump(), pair.id);
      real_rows.push_back(
          measure(pair.id, readPointCloud(pair.cloud), readImage(pair.image), *camera, pair.T_camera_lidar));
      printRow(real_rows.back());
    }
  std::printf("median lift over chance\n");
  summarise("  simulated single sweeps", simulated);
  summarise("  real pairs", real_rows);
}
