// The matching route measured per matcher: on simulated cases (dense accumulated solid-state scans and single
// spinning sweeps, random mountings) and on the real single sweeps in ../shared/data, how many mutual matches the
// matcher returns, how many of the lifted 2D-3D matches are correct (the LiDAR point projects within 8 px of the
// camera pixel under the ground truth), and how far the best candidate's rotation is from the truth.
// Usage: accuracy_matching_route [--xfeat MODEL.onnx] [--only CASE_SUBSTRING] [--matcher NAME_SUBSTRING] [--seeds N]
//                                 [--no-real] [--no-sim]
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "raves/core/opencv_bridge.hpp"
#include "raves/core/transform.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "raves/matching/feature_matcher.hpp"
#include "raves/matching/match_route.hpp"
#include "raves/matching/xfeat_matcher.hpp"
#include "raves/sim/simulation.hpp"
#include "real_pairs.hpp"

using namespace raves;

namespace {

struct Case {
  std::string name;
  PointCloud cloud;
  ImageU8 image;
  std::shared_ptr<const CameraModel> camera;
  Eigen::Isometry3d truth;
};

struct Row {
  int mutual = 0, lifted = 0, correct = 0, best_inliers = 0;
  double best_rotation_deg = 180.0;   ///< of the top candidate
  double nearest_rotation_deg = 180.0;  ///< of any candidate
  double seconds = 0.0;
};

Row measure(const Case& c, const Matcher& matcher) {
  const auto start = std::chrono::steady_clock::now();
  const MatchRouteResult r = runMatchRoute(c.cloud, c.image, *c.camera, matcher);
  Row row;
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (int n : r.matches_per_view) row.mutual += n;
  row.lifted = int(r.matches.size());
  for (const auto& m : r.matches) {
    const auto q = c.camera->project(c.truth * m.p_lidar);
    if (q && (*q - m.q_image).norm() < 8.0) ++row.correct;
  }
  for (std::size_t k = 0; k < r.candidates.size(); ++k) {
    const double e = rotationAngleDeg(r.candidates[k].T_camera_lidar.linear().transpose() * c.truth.linear());
    if (k == 0) row.best_rotation_deg = e, row.best_inliers = int(r.candidates[k].inliers.size());
    row.nearest_rotation_deg = std::min(row.nearest_rotation_deg, e);
  }
  return row;
}

std::vector<Case> simulatedCases(int seeds, const std::string& only) {
  struct Kind {
    sim::LidarKind lidar;
    double integration_s;
    const char* label;
  };
  const Kind kinds[] = {{sim::LidarKind::LivoxAvia, 2.0, "avia2s"}, {sim::LidarKind::Vlp16, 0.1, "vlp16"},
                        {sim::LidarKind::Hdl64, 0.1, "hdl64"}};
  const sim::SceneKind scenes[] = {sim::SceneKind::Outdoor, sim::SceneKind::Indoor, sim::SceneKind::SemiStructured};
  const char* scene_names[] = {"outdoor", "indoor", "semi"};
  std::vector<Case> cases;
  for (const Kind& kind : kinds)
    for (int s = 0; s < 3; ++s)
      for (int seed = 0; seed < seeds; ++seed) {
        sim::SimulationOptions o;
        o.scene = scenes[s];
        o.lidar = kind.lidar;
        o.integration_s = kind.integration_s;
        o.random_extrinsic = true;
        o.seed = 500 + seed;
        const std::string name = std::string("sim-") + kind.label + "-" + scene_names[s] + "-" + std::to_string(o.seed);
        if (name.find(only) == std::string::npos) continue;  // simulating takes a while: only what is asked for
        const sim::SimulatedCase sc = sim::simulate(o);
        cases.push_back({name, sc.clouds[sc.image_frame], sc.image, sc.camera, sc.T_camera_lidar});
      }
  return cases;
}

/// The non-cropped single-sweep pairs of KITTI and nuScenes.
std::vector<Case> realCases(const std::filesystem::path& dir) {
  std::vector<Case> cases;
  for (const bench::RealPair& pair : bench::realPairs(dir)) {
    if (pair.id.rfind("kitti-train", 0) != 0 && pair.id.rfind("nuscenes", 0) != 0) continue;
    CloudReadOptions read;
    if (pair.lidar_format == "nuscenes_bin") read.bin_fields = {"x", "y", "z", "intensity", "ring"};
    cases.push_back({pair.id, readPointCloud(pair.cloud, read),
                     fromMat<std::uint8_t>(cv::imread(pair.image.string(), cv::IMREAD_COLOR)),
                     cameraFromJsonText(pair.camera.dump(), pair.id), pair.T_camera_lidar});
  }
  return cases;
}

std::vector<std::unique_ptr<Matcher>> matchers(const std::string& xfeat_model) {
  std::vector<std::unique_ptr<Matcher>> all;
  const std::pair<FeatureDetector, FeaturePreprocess> variants[] = {
      {FeatureDetector::Sift, FeaturePreprocess::None},          {FeatureDetector::Sift, FeaturePreprocess::GradientMagnitude},
      {FeatureDetector::Sift, FeaturePreprocess::LocalContrast}, {FeatureDetector::Orb, FeaturePreprocess::GradientMagnitude},
      {FeatureDetector::Orb, FeaturePreprocess::LocalContrast},  {FeatureDetector::Akaze, FeaturePreprocess::GradientMagnitude},
      {FeatureDetector::Akaze, FeaturePreprocess::LocalContrast}};
  for (const auto& [detector, preprocess] : variants) {
    FeatureMatcherOptions o;
    o.detector = detector;
    o.preprocess = preprocess;
    all.push_back(std::make_unique<FeatureMatcher>(o));
  }
  if (!xfeat_model.empty() && std::filesystem::exists(xfeat_model)) all.push_back(std::make_unique<XFeatMatcher>(xfeat_model));
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  std::string xfeat = std::string(RAVES_SHARED_DATA_DIR) + "/../models/xfeat/xfeat.onnx", only, matcher_only;
  int seeds = 1;
  bool real = true, simulated = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--xfeat") && i + 1 < argc) xfeat = argv[++i];
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--matcher") && i + 1 < argc) matcher_only = argv[++i];
    else if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc) seeds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--no-real")) real = false;
    else if (!std::strcmp(argv[i], "--no-sim")) simulated = false;
  }
  std::vector<Case> cases;
  if (simulated) cases = simulatedCases(seeds, only);
  if (real)
    for (auto& c : realCases(RAVES_SHARED_DATA_DIR)) cases.push_back(std::move(c));
  const auto all = matchers(xfeat);

  std::printf("%-30s %-15s %7s %7s %7s %8s %9s %9s %7s\n", "case", "matcher", "mutual", "lifted", "correct", "inliers",
              "best_deg", "any_deg", "time_s");
  struct Tally {
    int cases = 0, mutual = 0, correct = 0, within2 = 0, within5 = 0;
  };
  std::map<std::string, Tally> tallies;  // per matcher and case family
  for (const Case& c : cases) {
    if (!only.empty() && c.name.find(only) == std::string::npos) continue;
    for (const auto& matcher : all) {
      if (!matcher_only.empty() && matcher->name().find(matcher_only) == std::string::npos) continue;
      const Row r = measure(c, *matcher);
      std::printf("%-30s %-15s %7d %7d %7d %8d %9.2f %9.2f %7.1f\n", c.name.c_str(), matcher->name().c_str(), r.mutual,
                  r.lifted, r.correct, r.best_inliers, r.best_rotation_deg, r.nearest_rotation_deg, r.seconds);
      std::fflush(stdout);
      const std::string family = c.name.substr(0, c.name.find('-', c.name.find('-') + 1));
      Tally& t = tallies[matcher->name() + " " + family];
      ++t.cases, t.mutual += r.mutual, t.correct += r.correct;
      t.within2 += r.best_rotation_deg < 2.0, t.within5 += r.best_rotation_deg < 5.0;
    }
  }
  std::printf("\n%-32s %6s %9s %9s %10s %10s\n", "matcher family", "cases", "mutual", "correct", "best<2deg", "best<5deg");
  for (const auto& [key, t] : tallies)
    std::printf("%-32s %6d %9d %9d %10d %10d\n", key.c_str(), t.cases, t.mutual, t.correct, t.within2, t.within5);
  return 0;
}
