#include "raves/mapping/local_map.hpp"

#include <unordered_map>

#include "raves/core/error.hpp"
#include "raves/mapping/deskew.hpp"
#include "raves/mapping/static_accumulation.hpp"
#include "raves/mapping/voxel_grid.hpp"

namespace raves::mapping {
namespace {

// The registration target as it grows: one centroid per voxel of everything registered so far.
class GrowingMap {
 public:
  explicit GrowingMap(float voxel) : voxel_(voxel) {}
  void add(const std::vector<Eigen::Vector3f>& points, const Eigen::Isometry3d& T_map_points) {
    const Eigen::Isometry3f T = T_map_points.cast<float>();
    for (const Eigen::Vector3f& local : points) {
      const Eigen::Vector3f p = T * local;
      // Eigen vectors are not zeroed by default construction: a new cell must start from an explicit zero (it
      // summed whatever the allocator left there, so maps differed from run to run).
      auto& cell = cells_.try_emplace(voxelKey(p, voxel_), Eigen::Vector3d::Zero(), 0).first->second;
      cell.first += p.cast<double>();
      ++cell.second;
    }
  }
  PlaneMap planes(const PlaneFitOptions& options) const {
    std::vector<Eigen::Vector3f> centroids;
    centroids.reserve(cells_.size());
    for (const auto& [key, cell] : cells_) centroids.push_back((cell.first / cell.second).cast<float>());
    return PlaneMap(std::move(centroids), options);
  }

 private:
  float voxel_;
  std::unordered_map<std::uint64_t, std::pair<Eigen::Vector3d, int>> cells_;
};

// Sweeps from the reference outwards: later ones forwards, then earlier ones backwards, so each starts from
// the constant-velocity extrapolation of two registered neighbours.
std::vector<std::size_t> registrationOrder(std::size_t count, std::size_t reference) {
  std::vector<std::size_t> order;
  for (std::size_t k = reference; k < count; ++k) order.push_back(k);
  for (std::size_t k = reference; k-- > 0;) order.push_back(k);
  return order;
}

class LocalMapper {
 public:
  LocalMapper(const std::vector<PointCloud>& sweeps, const LocalMapOptions& options, std::size_t reference)
      : sweeps_(sweeps), options_(options), reference_(reference), poses_(sweeps.size(), Eigen::Isometry3d::Identity()),
        twists_(sweeps.size(), Vector6d::Zero()), accelerations_(sweeps.size(), Vector6d::Zero()),
        fits_(sweeps.size()) {
    if (options.deskew)
      for (const PointCloud& s : sweeps) phases_.push_back(sweepPhases(s, options.timing));
  }

  void pass(int index) {
    const bool first = index == 0;
    if (!first && options_.deskew) estimateMotions(false);
    GrowingMap map(options_.map_voxel_m);
    const std::vector<std::size_t> order = registrationOrder(sweeps_.size(), reference_);
    for (std::size_t step = 0; step < order.size(); ++step) {
      const std::size_t k = order[step];
      if (options_.progress) options_.progress("register " + std::to_string(index + 1), double(step) / double(order.size()));
      if (k != reference_) {
        const PlaneMap target = map.planes(options_.planes);
        if (first) predict(k);
        register_(k, target);
        // The first pass knows the velocity only once the sweep is placed: deskew again with it, align again.
        if (first && options_.deskew) {
          twists_[k] = motionFromNeighbour(k);
          register_(k, target);
        }
      }
      map.add(voxelDownsample(deskewed(k).points, options_.map_voxel_m), poses_[k]);
    }
  }

  LocalMap merge() {
    if (options_.deskew) estimateMotions(options_.sway);
    std::vector<PointCloud> clouds;
    for (std::size_t k = 0; k < sweeps_.size(); ++k) clouds.push_back(deskewed(k));
    if (options_.progress) options_.progress("moving points", 0.0);
    MovingPointVote vote;
    if (options_.remove_moving) {
      std::vector<PlacedScan> placed;
      for (std::size_t k = 0; k < clouds.size(); ++k) placed.push_back({&clouds[k].points, poses_[k]});
      vote = voteMovingPoints(placed, options_.moving);
    }
    LocalMap result;
    result.reference_sweep = int(reference_);
    result.period_s = options_.timing.period_s;
    result.removed = vote.removed;
    for (std::size_t k = 0; k < clouds.size(); ++k) {
      PointCloud kept = options_.remove_moving ? withoutFlagged(clouds[k], vote.moving[k]) : clouds[k];
      const Eigen::Isometry3f T = poses_[k].cast<float>();
      for (Eigen::Vector3f& p : kept.points) p = T * p;
      kept.time.clear();  // the map is motion-compensated: per-point times no longer mean anything
      result.cloud.append(kept);
      SweepMotion motion{poses_[k], twists_[k], accelerations_[k], fits_[k].rms_m, fits_[k].correspondences, 0};
      if (options_.remove_moving) motion.removed = vote.removed_per_scan[k];
      result.trajectory.push_back(motion);
    }
    return result;
  }

 private:
  PointCloud deskewed(std::size_t k) const {
    return options_.deskew ? deskew(sweeps_[k], phases_[k], twists_[k], accelerations_[k]) : sweeps_[k];
  }

  // Each sweep's motion from the mid-sweep poses around it; its change only for the map. Merged under constant
  // acceleration, the sweeps of 15 simulated walks ended 0.11-0.25 deg (mean) from their simulated poses instead
  // of 0.16-0.31; registered under it too, a 10-sweep drive's mid-sweep poses moved up to 0.12 deg off instead of
  // 0.1 (a second difference of registered poses is noisier than the first). On a drive the change is that noise,
  // hence optional.
  void estimateMotions(bool with_acceleration) {
    for (std::size_t k = 0; k < sweeps_.size(); ++k) {
      twists_[k] = sweepTwist(poses_, k);
      accelerations_[k] = with_acceleration ? sweepAcceleration(poses_, k) : Vector6d::Zero();
    }
  }

  // The registered neighbour on the reference side, and the one beyond it.
  std::size_t towardsReference(std::size_t k) const { return k > reference_ ? k - 1 : k + 1; }

  void predict(std::size_t k) {
    const std::size_t a = towardsReference(k);
    const bool two_known = k > reference_ ? a > reference_ : a + 1 < sweeps_.size();
    if (!two_known) {
      poses_[k] = poses_[a];
      twists_[k] = Vector6d::Zero();
      return;
    }
    const std::size_t b = towardsReference(a);
    poses_[k] = poses_[a] * (poses_[b].inverse() * poses_[a]);
    twists_[k] = motionFromNeighbour(k);
  }

  // Body-frame motion per sweep period between sweep k and its registered neighbour, signed forwards in time.
  Vector6d motionFromNeighbour(std::size_t k) const {
    const std::size_t a = towardsReference(k);
    return k > a ? logSE3(poses_[a].inverse() * poses_[k]) : logSE3(poses_[k].inverse() * poses_[a]);
  }

  void register_(std::size_t k, const PlaneMap& target) {
    const std::vector<Eigen::Vector3f> source = voxelDownsample(deskewed(k).points, options_.registration_voxel_m);
    const IcpResult fit = alignPointToPlane(source, target, poses_[k], options_.icp);
    if (!fit.ok)
      throw InputError("sweep " + std::to_string(k), "registration failed: only " + std::to_string(fit.correspondences) +
                                                         " points near the map's surfaces");
    poses_[k] = fit.T_target_source;
    fits_[k] = fit;
  }

  const std::vector<PointCloud>& sweeps_;
  const LocalMapOptions& options_;
  std::size_t reference_;
  std::vector<std::vector<double>> phases_;
  std::vector<Eigen::Isometry3d> poses_;  ///< T_map_lidar at mid-sweep
  std::vector<Vector6d> twists_, accelerations_;
  std::vector<IcpResult> fits_;
};

}  // namespace

LocalMap buildLocalMap(const std::vector<PointCloud>& sweeps, const LocalMapOptions& options) {
  if (sweeps.empty()) throw InputError("local map", "no sweeps given");
  const int reference = options.reference_sweep.value_or(int(sweeps.size()) / 2);
  if (reference < 0 || reference >= int(sweeps.size()))
    throw InputError("--image-sweep", "must be in [0, " + std::to_string(sweeps.size()) + ")");
  if (options.passes < 1) throw InputError("local map", "at least one registration pass is needed");
  for (std::size_t k = 0; k < sweeps.size(); ++k)
    if (sweeps[k].empty()) throw InputError("sweep " + std::to_string(k), "has no points");
  LocalMapper mapper(sweeps, options, std::size_t(reference));
  for (int p = 0; p < options.passes; ++p) mapper.pass(p);
  return mapper.merge();
}

LocalMap shifted(LocalMap map, const Eigen::Vector3d& offset) {
  translate(map.cloud, offset);
  Eigen::Isometry3d by = Eigen::Isometry3d::Identity();
  by.translation() = offset;
  for (SweepMotion& motion : map.trajectory) {
    motion.T_map_lidar = by * motion.T_map_lidar * by.inverse();
    // The body-frame twist seen from the moved origin (its adjoint): the turn adds a velocity about it.
    motion.twist.tail<3>() += offset.cross(motion.twist.head<3>());
    motion.acceleration.tail<3>() += offset.cross(motion.acceleration.head<3>());
  }
  return map;
}

}  // namespace raves::mapping
