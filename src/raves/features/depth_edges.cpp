#include "raves/features/depth_edges.hpp"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>

namespace raves {
namespace {

using Key = std::uint64_t;
constexpr int kBits = 21;
constexpr std::int64_t kOffset = std::int64_t(1) << (kBits - 1);

Key packKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  const auto m = [](std::int64_t v) { return std::uint64_t(std::clamp<std::int64_t>(v + kOffset, 0, (1 << kBits) - 1)); };
  return (m(x) << (2 * kBits)) | (m(y) << kBits) | m(z);
}
Eigen::Vector3i unpackKey(Key k) {
  const std::uint64_t mask = (std::uint64_t(1) << kBits) - 1;
  return {int(std::int64_t((k >> (2 * kBits)) & mask) - kOffset), int(std::int64_t((k >> kBits) & mask) - kOffset),
          int(std::int64_t(k & mask) - kOffset)};
}

struct Plane {
  Eigen::Vector3f normal;
  float d;  // normal . x + d = 0
  std::vector<Eigen::Vector3f> inliers;
};

// PCA of points: centroid, eigenvalues ascending, eigenvectors.
struct Pca {
  Eigen::Vector3f mean;
  Eigen::Vector3f values;
  Eigen::Matrix3f vectors;
};
Pca pca(const std::vector<Eigen::Vector3f>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p.cast<double>();
  mean /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    cov += d * d.transpose();
  }
  cov /= double(pts.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return {mean.cast<float>(), eig.eigenvalues().cast<float>(), eig.eigenvectors().cast<float>()};
}

// Sequential RANSAC planes in one voxel's points.
std::vector<Plane> fitPlanes(std::vector<Eigen::Vector3f> pts, float threshold, float minExtent,
                             const DepthEdgeOptions& o, std::mt19937& rng) {
  std::vector<Plane> planes;
  std::vector<char> inlier;
  while (int(planes.size()) < o.max_planes && int(pts.size()) >= o.min_plane_points) {
    std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
    int bestCount = 0;
    Eigen::Vector3f bestN = Eigen::Vector3f::Zero();
    float bestD = 0;
    // Hypotheses are scored on at most kScore evenly strided points (dense clouds put thousands in a voxel).
    constexpr std::size_t kScore = 300;
    const std::size_t stride = std::max<std::size_t>(1, pts.size() / kScore);
    const int minScore = int(o.min_plane_points / stride);
    for (int it = 0; it < o.ransac_iterations; ++it) {
      const std::size_t a = pick(rng), b = pick(rng), c = pick(rng);
      if (a == b || b == c || a == c) continue;
      Eigen::Vector3f n = (pts[b] - pts[a]).cross(pts[c] - pts[a]);
      const float len = n.norm();
      if (len < 1e-6f) continue;
      n /= len;
      const float d = -n.dot(pts[a]);
      int count = 0;
      for (std::size_t i = 0; i < pts.size(); i += stride) count += std::abs(n.dot(pts[i]) + d) < threshold;
      if (count > bestCount) {
        bestCount = count;
        bestN = n;
        bestD = d;
      }
    }
    if (bestCount < std::max(3, minScore)) break;
    // Refine by PCA of the inliers, then take the inliers of the refined plane.
    std::vector<Eigen::Vector3f> in;
    for (const auto& p : pts)
      if (std::abs(bestN.dot(p) + bestD) < threshold) in.push_back(p);
    const Pca fit = pca(in);
    Eigen::Vector3f n = fit.vectors.col(0).normalized();
    float d = -n.dot(fit.mean);
    inlier.assign(pts.size(), 0);
    in.clear();
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (std::abs(n.dot(pts[i]) + d) < threshold) {
        inlier[i] = 1;
        in.push_back(pts[i]);
      }
    if (int(in.size()) < o.min_plane_points) break;
    const Pca check = pca(in);
    std::vector<Eigen::Vector3f> rest;
    rest.reserve(pts.size() - in.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (!inlier[i]) rest.push_back(pts[i]);
    pts.swap(rest);
    // A line-like inlier set (one scan line, a pole) defines no plane: drop it, keep looking.
    if (std::sqrt(std::max(0.0f, check.values(1))) < minExtent) continue;
    planes.push_back({n, d, std::move(in)});
  }
  return planes;
}

struct LineResult {
  std::vector<EdgePoint3D> points;
};

// Samples along the intersection of two planes inside [lo, hi], where both planes have support.
std::vector<EdgePoint3D> sampleIntersection(const Plane& p1, const Plane& p2, const Eigen::Vector3f& lo,
                                            const Eigen::Vector3f& hi, float support, float gap, float threshold,
                                            float spacing) {
  std::vector<EdgePoint3D> out;
  Eigen::Vector3f dir = p1.normal.cross(p2.normal);
  const float s = dir.norm();
  if (s < 1e-6f) return out;
  dir /= s;
  // The point of the line nearest the voxel centre: solve n1.x = -d1, n2.x = -d2, dir.x = dir.c.
  const Eigen::Vector3f centre = 0.5f * (lo + hi);
  Eigen::Matrix3f A;
  A.row(0) = p1.normal.transpose();
  A.row(1) = p2.normal.transpose();
  A.row(2) = dir.transpose();
  const Eigen::Vector3f origin = A.colPivHouseholderQr().solve(Eigen::Vector3f(-p1.d, -p2.d, dir.dot(centre)));
  // Clip the line to the voxel box (slabs).
  float tmin = -1e9f, tmax = 1e9f;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(dir[k]) < 1e-9f) {
      if (origin[k] < lo[k] || origin[k] >= hi[k]) return out;
      continue;
    }
    float t0 = (lo[k] - origin[k]) / dir[k], t1 = (hi[k] - origin[k]) / dir[k];
    if (t0 > t1) std::swap(t0, t1);
    tmin = std::max(tmin, t0);
    tmax = std::min(tmax, t1);
  }
  if (!(tmax > tmin)) return out;
  // Each plane's inliers near the line, as sorted positions along it.
  // Points on both planes (the strip of one surface within the other's inlier distance) say nothing about
  // where each face ends: only points clear of the other plane count.
  auto supportAlong = [&](const Plane& p, const Plane& other) {
    std::vector<float> ts;
    for (const auto& q : p.inliers) {
      if (std::abs(other.normal.dot(q) + other.d) < threshold) continue;
      const Eigen::Vector3f v = q - origin;
      const float t = v.dot(dir);
      if ((v - t * dir).squaredNorm() < support * support) ts.push_back(t);
    }
    std::sort(ts.begin(), ts.end());
    return ts;
  };
  const std::vector<float> s1 = supportAlong(p1, p2), s2 = supportAlong(p2, p1);
  if (s1.size() < 2 || s2.size() < 2) return out;
  // A sample needs, on each plane, support within `gap` along the line (bridging the gaps between scan lines) and must lie within that plane's supported extent (no overshoot past a face's end).
  const float slack = 0.5f * spacing;
  auto near = [&](const std::vector<float>& ts, float t) {
    if (t < ts.front() - slack || t > ts.back() + slack) return false;
    auto it = std::lower_bound(ts.begin(), ts.end(), t - gap);
    return it != ts.end() && *it <= t + gap;
  };
  // Samples on a global grid along the line so that neighbouring voxels continue the same spacing.
  for (float t = std::ceil(tmin / spacing) * spacing; t < tmax; t += spacing) {
    if (!near(s1, t) || !near(s2, t)) continue;
    EdgePoint3D e;
    e.point = origin + t * dir;
    e.direction = dir;
    e.kind = EdgeKind::PlaneIntersection;
    out.push_back(e);
  }
  return out;
}

struct VoxelOutput {
  std::vector<std::vector<EdgePoint3D>> lines;
  std::size_t planes = 0;
};

}  // namespace

std::vector<EdgePoint3D> extractDepthEdges(const PointCloud& cloud, const DepthEdgeOptions& o, DepthEdgeStats* stats) {
  if (o.sample_spacing <= 0.0f) throw std::invalid_argument("extractDepthEdges: sample_spacing must be positive");
  for (float s : o.voxel_sizes)
    if (!(s > 0.0f)) throw std::invalid_argument("extractDepthEdges: voxel sizes must be positive");
  std::vector<float> sizes = o.voxel_sizes;
  std::sort(sizes.begin(), sizes.end());
  const float cosMin = std::cos(o.min_angle_deg * float(M_PI) / 180.0f);  // |cos| below this: steep enough
  const float cosMax = std::cos(o.max_angle_deg * float(M_PI) / 180.0f);

  std::vector<std::uint32_t> usable;
  usable.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    if (!p.allFinite()) continue;
    if (o.max_range > 0.0f && p.squaredNorm() > o.max_range * o.max_range) continue;
    usable.push_back(std::uint32_t(i));
  }

  std::vector<EdgePoint3D> result;
  // Spatial hash of accepted samples for de-duplication across scales.
  const float cell = std::max(o.dedup_radius, 1e-3f);
  std::unordered_map<Key, std::vector<std::uint32_t>> accepted;
  auto cellOf = [&](const Eigen::Vector3f& p) {
    return Eigen::Vector3i(int(std::floor(p.x() / cell)), int(std::floor(p.y() / cell)), int(std::floor(p.z() / cell)));
  };
  const float cosDup = std::cos(30.0f * float(M_PI) / 180.0f);
  std::int32_t nextLine = 0;

  for (float size : sizes) {
    DepthEdgeStats::Scale st;
    st.voxel_size = size;
    const float margin = std::clamp(o.voxel_margin, 0.0f, 0.49f) * size;
    // (voxel, point) pairs: each point in its own voxel and in neighbours whose margin reaches it.
    std::vector<std::pair<Key, std::uint32_t>> pairs;
    pairs.reserve(usable.size() * 2);
    for (std::uint32_t i : usable) {
      const Eigen::Vector3f& p = cloud.points[i];
      std::int64_t base[3], lo[3], hi[3];
      for (int k = 0; k < 3; ++k) {
        base[k] = std::int64_t(std::floor(p[k] / size));
        const float f = p[k] - float(base[k]) * size;
        lo[k] = f < margin ? base[k] - 1 : base[k];
        hi[k] = f > size - margin ? base[k] + 1 : base[k];
      }
      for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
        for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
          for (std::int64_t z = lo[2]; z <= hi[2]; ++z) pairs.emplace_back(packKey(x, y, z), i);
    }
    tbb::parallel_sort(pairs.begin(), pairs.end());
    std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end) in pairs
    for (std::size_t b = 0; b < pairs.size();) {
      std::size_t e = b;
      while (e < pairs.size() && pairs[e].first == pairs[b].first) ++e;
      if (int(e - b) >= o.min_voxel_points) groups.emplace_back(b, e);
      b = e;
    }
    st.voxels = groups.size();
    const float threshold = std::max(o.plane_distance_abs, o.plane_distance_rel * size);
    const float minExtent = o.min_plane_extent_rel * size;
    const float support = std::max(o.support_radius_abs, o.support_radius_rel * size);
    std::vector<VoxelOutput> outputs(groups.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, groups.size(), 16), [&](const auto& range) {
      for (std::size_t g = range.begin(); g != range.end(); ++g) {
        const auto [b, e] = groups[g];
        const Key key = pairs[b].first;
        std::vector<Eigen::Vector3f> pts;
        pts.reserve(e - b);
        for (std::size_t i = b; i < e; ++i) pts.push_back(cloud.points[pairs[i].second]);
        std::mt19937 rng(std::uint32_t(o.seed ^ (key * 0x9E3779B97F4A7C15ull) ^ (key >> 29)));
        const std::size_t voxelPoints = pts.size();
        const auto planes = fitPlanes(std::move(pts), threshold, minExtent, o, rng);
        outputs[g].planes = planes.size();
        if (planes.size() < 2) continue;
        // Vegetation and clutter: planes that explain little of the voxel are chance alignments.
        std::size_t explained = 0;
        for (const auto& p : planes) explained += p.inliers.size();
        if (double(explained) < o.min_explained_fraction * double(voxelPoints)) continue;
        const Eigen::Vector3i v = unpackKey(key);
        // Sample in the voxel grown by half the margin: an edge lying on a voxel face (walls and boxes are often
        // aligned with the grid) is then found by both neighbours instead of neither; de-duplication below
        // keeps one copy.
        const Eigen::Vector3f lo = v.cast<float>() * size - Eigen::Vector3f::Constant(0.5f * margin),
                              hi = lo + Eigen::Vector3f::Constant(size + margin);
        for (std::size_t i = 0; i < planes.size(); ++i)
          for (std::size_t j = i + 1; j < planes.size(); ++j) {
            const float c = planes[i].normal.dot(planes[j].normal);
            const float absC = std::abs(c);
            // The normals' signs are arbitrary: an angle in [min, max] means |cos| below both bounds' |cos|.
            if (absC > cosMin || absC > std::abs(cosMax)) continue;
            auto samples = sampleIntersection(planes[i], planes[j], lo, hi, support, o.support_gap_factor * support, threshold,
                                              o.sample_spacing);
            if (!samples.empty()) outputs[g].lines.push_back(std::move(samples));
          }
      }
    });
    // Merge in voxel order (deterministic), dropping samples of another line that an earlier line (a finer
    // scale, or a neighbouring voxel) already has.
    for (auto& out : outputs) {
      st.planes += out.planes;
      for (auto& line : out.lines) {
        bool any = false;
        for (auto& e : line) {
          bool dup = false;
          const Eigen::Vector3i c = cellOf(e.point);
          for (int dx = -1; dx <= 1 && !dup; ++dx)
            for (int dy = -1; dy <= 1 && !dup; ++dy)
              for (int dz = -1; dz <= 1 && !dup; ++dz) {
                auto it = accepted.find(packKey(c.x() + dx, c.y() + dy, c.z() + dz));
                if (it == accepted.end()) continue;
                for (std::uint32_t idx : it->second) {
                  const auto& a = result[idx];
                  if (a.line_id != nextLine && (a.point - e.point).squaredNorm() < o.dedup_radius * o.dedup_radius &&
                      std::abs(a.direction.dot(e.direction)) > cosDup) {
                    dup = true;
                    break;
                  }
                }
              }
          if (dup) continue;
          e.line_id = nextLine;
          accepted[packKey(c.x(), c.y(), c.z())].push_back(std::uint32_t(result.size()));
          result.push_back(e);
          ++st.points;
          any = true;
        }
        if (any) {
          ++nextLine;
          ++st.lines;
        }
      }
    }
    if (stats) stats->scales.push_back(st);
  }
  return result;
}

}  // namespace raves
