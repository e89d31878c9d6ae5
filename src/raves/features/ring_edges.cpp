#include "raves/features/ring_edges.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace raves {
namespace {

constexpr float kPi = 3.14159265358979f;

struct Candidate {
  std::uint32_t point;  // index into the cloud
  float azimuth;        // radians
  float range;
  EdgeKind kind;
  std::int8_t side;     // +1 when the far (discontinuity) or brighter (intensity) side lies at increasing azimuth
  std::int64_t across = -1;  // the point across the edge: a jump's far point, an intensity step's other side
};

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

std::vector<Candidate> ringCandidates(const PointCloud& cloud, const std::vector<std::uint32_t>& members,
                                      const RingEdgeOptions& o) {
  std::vector<Candidate> out;
  const std::size_t m = members.size();
  if (m < 4) return out;
  std::vector<float> az(m), range(m);
  for (std::size_t k = 0; k < m; ++k) {
    const auto& p = cloud.points[members[k]];
    az[k] = std::atan2(p.y(), p.x());
    range[k] = p.norm();
  }
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return az[a] < az[b]; });
  std::vector<std::uint32_t> id(m);
  std::vector<float> a(m), r(m);
  for (std::size_t k = 0; k < m; ++k) id[k] = members[order[k]], a[k] = az[order[k]], r[k] = range[order[k]];
  std::vector<float> steps;
  for (std::size_t k = 0; k + 1 < m; ++k) steps.push_back(a[k + 1] - a[k]);
  const auto at = steps.begin() + std::min(steps.size() - 1, std::size_t(o.step_quantile * float(steps.size())));
  std::nth_element(steps.begin(), at, steps.end());
  const float step = std::max(*at, 1e-5f);
  const float maxGap = o.max_gap_steps * step;
  // Neighbour of k in direction dir (+1 / -1), or -1 when beyond a gap; the ring closes over 360 degrees.
  auto neighbour = [&](std::size_t k, int dir) -> long {
    const long j = (long(k) + dir + long(m)) % long(m);
    float gap = dir > 0 ? a[j] - a[k] : a[k] - a[j];
    if (gap < 0) gap += 2.0f * kPi;
    return gap <= maxGap ? j : -1;
  };
  auto isJump = [&](float r1, float r2) {
    return std::abs(r1 - r2) > std::max(o.min_jump, o.jump_ratio * std::min(r1, r2));
  };
  auto usable = [&](float rr) { return rr >= o.min_range && (o.max_range <= 0.0f || rr <= o.max_range); };
  // Whether value[k] is the largest within `reach` ring positions either side (ties go to the earlier one).
  auto strongestWithin = [&](const std::vector<float>& value, std::size_t k, long reach) {
    for (long s = 1; s <= reach; ++s)
      for (int dir : {-1, 1}) {
        const std::size_t j = std::size_t((long(k) + dir * s + long(m)) % long(m));
        if (value[j] > value[k] || (value[j] == value[k] && dir < 0)) return false;
      }
    return true;
  };

  std::vector<char> isEdge(m, 0);
  for (std::size_t k = 0; k < m; ++k) {
    const long j = neighbour(k, +1);
    if (j < 0 || !isJump(r[k], r[j])) continue;
    const std::size_t nearK = r[k] < r[j] ? k : std::size_t(j), farK = r[k] < r[j] ? std::size_t(j) : k;
    if (!usable(r[nearK])) continue;
    const int towardsFar = nearK == k ? +1 : -1;
    if (o.require_near_support) {
      const long s = neighbour(nearK, -towardsFar);
      if (s < 0 || isJump(r[nearK], r[s])) continue;
    }
    Candidate c{id[nearK], a[nearK], r[nearK], EdgeKind::DepthDiscontinuity, std::int8_t(towardsFar), std::int64_t(id[farK])};
    isEdge[nearK] = 1;
    out.push_back(c);
  }
  if (o.normal_changes) {
    const float cosCrease = std::cos(o.crease_angle_deg * kPi / 180.0f);
    // End of the chord from k in direction dir: the first point at least `crease_baseline` away (and 3 steps),
    // through continuous neighbours only; -1 when there is none.
    auto chordEnd = [&](std::size_t k, int dir) -> long {
      long cur = long(k);
      const Eigen::Vector3f& p = cloud.points[id[k]];
      for (int s = 1; s <= o.crease_max_steps; ++s) {
        const long nx = neighbour(std::size_t(cur), dir);
        if (nx < 0 || isJump(r[cur], r[nx])) return -1;
        cur = nx;
        if (s >= 3 && (cloud.points[id[cur]] - p).norm() >= o.crease_baseline) return cur;
      }
      return -1;
    };
    std::vector<float> bend(m, 0.0f);
    std::vector<long> reach(m, 0);
    for (std::size_t k = 0; k < m; ++k) {
      if (isEdge[k] || !usable(r[k])) continue;
      const long b = chordEnd(k, -1), f = chordEnd(k, +1);
      if (b < 0 || f < 0) continue;
      const Eigen::Vector3f& p = cloud.points[id[k]];
      const Eigen::Vector3f v1 = (p - cloud.points[id[b]]).normalized(), v2 = (cloud.points[id[f]] - p).normalized();
      const float c = v1.dot(v2);
      if (c < cosCrease) bend[k] = 1.0f - c;
      reach[k] = std::max<long>(1, std::min<long>(std::abs(long(k) - b), std::abs(f - long(k))) / 2);
    }
    // Non-maximum suppression within half a chord.
    for (std::size_t k = 0; k < m; ++k)
      if (bend[k] > 0.0f && strongestWithin(bend, k, reach[k]))
        out.push_back({id[k], a[k], r[k], EdgeKind::NormalChange, 0, -1});
  }
  if (o.intensity_changes && cloud.intensity.size() == cloud.size()) {
    // The step between k and its next neighbour, as a share of the sides' sum, 0 where there is none: between the
    // medians of the four points on either side, each side spanning a small part of the step.
    constexpr int kSide = 4;
    std::vector<float> step(m, 0.0f);
    std::vector<char> brighter_after(m, 0);
    std::vector<long> after_k(m, -1);
    for (std::size_t k = 0; k < m; ++k) {
      if (!usable(r[k]) || isEdge[k]) continue;
      std::array<long, 2 * kSide> run;  // k-3 .. k+4, continuous neighbours only
      run[kSide - 1] = long(k);
      bool continuous = true;
      for (int s = kSide - 2; s >= 0 && continuous; --s) {
        run[s] = neighbour(std::size_t(run[s + 1]), -1);
        continuous = run[s] >= 0 && !isJump(r[run[s]], r[run[s + 1]]);
      }
      for (int s = kSide; s < 2 * kSide && continuous; ++s) {
        run[s] = neighbour(std::size_t(run[s - 1]), +1);
        continuous = run[s] >= 0 && !isJump(r[run[s]], r[run[s - 1]]);
      }
      if (!continuous) continue;
      std::array<float, kSide> left, right;
      for (int s = 0; s < kSide; ++s) {
        left[s] = cloud.intensity[id[std::size_t(run[s])]];
        right[s] = cloud.intensity[id[std::size_t(run[kSide + s])]];
      }
      std::sort(left.begin(), left.end());
      std::sort(right.begin(), right.end());
      const float l = 0.5f * (left[1] + left[2]), rr = 0.5f * (right[1] + right[2]);
      const float rise = rr - l;
      if (!(l + rr > 0.0f) || std::abs(rise) < o.intensity_contrast * (l + rr)) continue;
      const float flat = o.intensity_flatness * std::abs(rise);
      if (left.back() - left.front() > flat || right.back() - right.front() > flat) continue;
      step[k] = std::abs(rise) / (l + rr);
      brighter_after[k] = rise > 0;
      after_k[k] = run[kSide];
    }
    // The step's position is where it is strongest among its neighbours.
    for (std::size_t k = 0; k < m; ++k)
      if (step[k] > 0.0f && strongestWithin(step, k, 2))
        out.push_back({id[k], a[k], r[k], EdgeKind::IntensityChange, std::int8_t(brighter_after[k] ? 1 : -1),
                       std::int64_t(id[std::size_t(after_k[k])])});
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) { return x.azimuth < y.azimuth; });
  return out;
}

}  // namespace

RingEdges extractRingEdges(const PointCloud& cloud, const RingEdgeOptions& o) {
  RingEdges result;
  if (cloud.empty()) return result;
  std::vector<std::uint16_t> ring;
  if (cloud.hasRing() && cloud.ring.size() == cloud.size()) {
    ring = cloud.ring;
    result.rings = orderRingsByElevation(cloud, ring);
  } else {
    RingEstimate est = estimateRings(cloud, o.ring_estimation);
    ring = std::move(est.ring);
    result.rings = est.count;
    result.rings_estimated = true;
  }
  int maxRing = 0;
  for (auto r : ring) maxRing = std::max<int>(maxRing, r);
  std::vector<std::vector<std::uint32_t>> members(maxRing + 1);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.points[i].allFinite()) members[ring[i]].push_back(std::uint32_t(i));
  std::vector<std::vector<Candidate>> perRing(members.size());
  tbb::parallel_for(std::size_t(0), members.size(), [&](std::size_t r) { perRing[r] = ringCandidates(cloud, members[r], o); });

  // Link each edge to the nearest edge of the same kind and side on the adjacent rings (or the next ones).
  std::vector<std::size_t> offset(perRing.size() + 1, 0);
  for (std::size_t r = 0; r < perRing.size(); ++r) offset[r + 1] = offset[r] + perRing[r].size();
  const std::size_t total = offset.back();
  std::vector<int> parent(total);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<Eigen::Vector3f> direction(total, Eigen::Vector3f::Zero());
  std::vector<std::array<long, 2>> links(total, {-1, -1});
  tbb::parallel_for(std::size_t(0), perRing.size(), [&](std::size_t r) {
    for (std::size_t k = 0; k < perRing[r].size(); ++k) {
      const Candidate& c = perRing[r][k];
      const Eigen::Vector3f& p = cloud.points[c.point];
      const float radius = std::max(o.direction_radius_abs, o.direction_radius_rel * c.range);
      const float dAz = radius / std::max(c.range * 0.5f, 1e-3f);  // generous: rings below are closer
      for (int side = 0; side < 2; ++side) {
        const int dr = side == 0 ? -1 : +1;
        for (int hop = 1; hop <= 2; ++hop) {
          const long rr = long(r) + dr * hop;
          if (rr < 0 || rr >= long(perRing.size())) break;
          const auto& list = perRing[rr];
          auto lo = std::lower_bound(list.begin(), list.end(), c.azimuth - dAz,
                                     [](const Candidate& x, float v) { return x.azimuth < v; });
          long best = -1;
          float bestD = radius;
          for (auto it = lo; it != list.end() && it->azimuth <= c.azimuth + dAz; ++it) {
            if (it->kind != c.kind || it->side != c.side) continue;
            const float d = (cloud.points[it->point] - p).norm();
            if (d < bestD) bestD = d, best = long(offset[rr] + (it - list.begin()));
          }
          if (best >= 0) {
            links[offset[r] + k][side] = best;
            break;
          }
        }
      }
    }
  });
  auto pointOf = [&](std::size_t g) {
    const std::size_t r = std::size_t(std::upper_bound(offset.begin(), offset.end(), g) - offset.begin()) - 1;
    return cloud.points[perRing[r][g - offset[r]].point];
  };
  for (std::size_t g = 0; g < total; ++g) {
    const long below = links[g][0], above = links[g][1];
    Eigen::Vector3f d = Eigen::Vector3f::Zero();
    if (below >= 0 && above >= 0) d = pointOf(std::size_t(above)) - pointOf(std::size_t(below));
    else if (above >= 0) d = pointOf(std::size_t(above)) - pointOf(g);
    else if (below >= 0) d = pointOf(g) - pointOf(std::size_t(below));
    if (d.norm() > 1e-6f) direction[g] = d.normalized();
    for (long l : {below, above})
      if (l >= 0) parent[findRoot(parent, int(g))] = findRoot(parent, int(l));
  }
  std::vector<int> size(total, 0), lineId(total, -1);
  for (std::size_t g = 0; g < total; ++g) ++size[findRoot(parent, int(g))];
  int next = 0;
  for (std::size_t g = 0; g < total; ++g) {
    const int root = findRoot(parent, int(g));
    if (size[root] < 2) continue;
    if (lineId[root] < 0) lineId[root] = next++;
  }
  for (std::size_t r = 0; r < perRing.size(); ++r)
    for (std::size_t k = 0; k < perRing[r].size(); ++k) {
      const Candidate& c = perRing[r][k];
      const std::size_t g = offset[r] + k;
      EdgePoint3D e;
      // An intensity step lies between its two points.
      e.point = c.kind == EdgeKind::IntensityChange
                    ? Eigen::Vector3f(0.5f * (cloud.points[c.point] + cloud.points[std::size_t(c.across)]))
                    : cloud.points[c.point];
      e.direction = direction[g];
      e.kind = c.kind;
      e.source_index = c.point;
      const int root = findRoot(parent, int(g));
      e.line_id = size[root] >= 2 ? lineId[root] : -1;
      result.edges.push_back(e);
      if (c.kind == EdgeKind::DepthDiscontinuity) ++result.discontinuities;
      else if (c.kind == EdgeKind::IntensityChange) ++result.intensity_changes;
      else ++result.creases;
      if (e.hasDirection()) ++result.with_direction;
      if (o.shadows && c.kind == EdgeKind::DepthDiscontinuity) {
        EdgePoint3D s;
        s.point = cloud.points[std::size_t(c.across)];
        s.kind = EdgeKind::Shadow;
        s.source_index = c.across;
        result.shadows.push_back(s);
      }
    }
  return result;
}

}  // namespace raves
