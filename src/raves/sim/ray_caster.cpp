#include "raves/sim/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "raves/sim/primitive_intersection.hpp"

namespace raves::sim {
namespace {

constexpr int kBins = 16;
constexpr std::uint32_t kMaxLeaf = 4;
constexpr std::uint32_t kLargestSetApart = 8;  // size splits try setting apart the 1..8 largest primitives
constexpr int kSurfaceAreaDepth = 64;          // below this depth splits are balanced, which bounds the depth
constexpr int kStackSize = 128;
constexpr float kNodeCost = 0.5f;  // one box test, in units of one primitive test
constexpr float kMiss = std::numeric_limits<float>::infinity();

struct Box {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  void grow(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  void grow(const Eigen::Vector3f& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  float halfArea() const {
    const Eigen::Vector3f e = (hi - lo).cwiseMax(0.0f);
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  }
};

}  // namespace

struct RayCaster::Build {
  std::vector<Box> bounds;
  std::vector<Eigen::Vector3f> centre;
};

RayCaster::RayCaster(const Scene& scene) : scene_(scene) {
  const auto n = std::uint32_t(scene.primitives.size());
  if (n == 0) return;
  Build b;
  b.bounds.resize(n);
  b.centre.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    primitiveBounds(scene.primitives[i], b.bounds[i].lo, b.bounds[i].hi);
    b.centre[i] = 0.5f * (b.bounds[i].lo + b.bounds[i].hi);
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  nodes_.reserve(2 * std::size_t(n));
  nodes_.emplace_back();
  build(b, 0, 0, n);
}

void RayCaster::build(Build& b, std::uint32_t node, std::uint32_t begin, std::uint32_t end) {
  struct Frame {
    std::uint32_t node, begin, end;
    int depth;
  };
  std::vector<Frame> todo{{node, begin, end, 0}};
  while (!todo.empty()) {
    const Frame f = todo.back();
    todo.pop_back();
    const std::uint32_t n = f.end - f.begin;
    Box box, centres;
    for (std::uint32_t i = f.begin; i < f.end; ++i) {
      box.grow(b.bounds[order_[i]]);
      centres.grow(b.centre[order_[i]]);
    }
    Node& out = nodes_[f.node];
    for (int k = 0; k < 3; ++k) out.lo[k] = box.lo[k], out.hi[k] = box.hi[k];
    out.first = f.begin;
    out.count = n;
    if (n <= 1) continue;

    // Candidate splits, each costed by the surface-area heuristic relative to this node's area.
    const float area = std::max(box.halfArea(), 1e-12f);
    float best_cost = n <= kMaxLeaf ? float(n) : kMiss;
    int best_axis = -1, best_bin = 0;  // axis 3: the size split, best_bin primitives set apart
    const bool balanced = f.depth >= kSurfaceAreaDepth;
    for (int k = 0; k < 3 && !balanced; ++k) {
      const float lo = centres.lo[k], extent = centres.hi[k] - lo;
      if (!(extent > 0)) continue;
      Box bins[kBins];
      std::uint32_t counts[kBins] = {};
      for (std::uint32_t i = f.begin; i < f.end; ++i) {
        const int bin = std::min(kBins - 1, int((b.centre[order_[i]][k] - lo) / extent * kBins));
        bins[bin].grow(b.bounds[order_[i]]);
        ++counts[bin];
      }
      float right_area[kBins];
      std::uint32_t right_count[kBins];
      Box right;
      std::uint32_t count = 0;
      for (int s = kBins - 1; s > 0; --s) {
        right.grow(bins[s]);
        count += counts[s];
        right_area[s] = right.halfArea(), right_count[s] = count;
      }
      Box left;
      count = 0;
      for (int s = 1; s < kBins; ++s) {
        left.grow(bins[s - 1]);
        count += counts[s - 1];
        if (count == 0 || right_count[s] == 0) continue;
        const float cost = kNodeCost + (left.halfArea() * float(count) + right_area[s] * float(right_count[s])) / area;
        if (cost < best_cost) best_cost = cost, best_axis = k, best_bin = s;
      }
    }
    if (!balanced) {
      // The largest primitives first (ties by index, so the build does not depend on the sort's algorithm).
      std::sort(order_.begin() + f.begin, order_.begin() + f.end, [&](std::uint32_t x, std::uint32_t y) {
        const float ax = b.bounds[x].halfArea(), ay = b.bounds[y].halfArea();
        return ax > ay || (ax == ay && x < y);
      });
      std::vector<float> rest_area(n + 1, 0.0f);
      Box rest;
      for (std::uint32_t m = n; m-- > 1;) {
        rest.grow(b.bounds[order_[f.begin + m]]);
        rest_area[m] = rest.halfArea();
      }
      Box largest;
      for (std::uint32_t m = 1; m <= std::min(kLargestSetApart, n - 1); ++m) {
        largest.grow(b.bounds[order_[f.begin + m - 1]]);
        const float cost = kNodeCost + (largest.halfArea() * float(m) + rest_area[m] * float(n - m)) / area;
        if (cost < best_cost) best_cost = cost, best_axis = 3, best_bin = int(m);
      }
    }
    if (best_axis < 0 && n <= kMaxLeaf) continue;  // a leaf is cheapest

    std::uint32_t mid;
    if (best_axis == 3) {
      mid = f.begin + std::uint32_t(best_bin);
    } else if (best_axis >= 0) {
      const int k = best_axis;
      const float lo = centres.lo[k], extent = centres.hi[k] - lo;
      mid = std::uint32_t(std::partition(order_.begin() + f.begin, order_.begin() + f.end,
                                         [&](std::uint32_t i) {
                                           return std::min(kBins - 1, int((b.centre[i][k] - lo) / extent * kBins)) < best_bin;
                                         }) -
                          order_.begin());
    } else {  // too deep, or nothing to separate: halves along the widest spread of centres
      int k = 0;
      for (int j = 1; j < 3; ++j)
        if (centres.hi[j] - centres.lo[j] > centres.hi[k] - centres.lo[k]) k = j;
      mid = f.begin + n / 2;
      std::nth_element(order_.begin() + f.begin, order_.begin() + mid, order_.begin() + f.end,
                       [&](std::uint32_t x, std::uint32_t y) {
                         return b.centre[x][k] < b.centre[y][k] || (b.centre[x][k] == b.centre[y][k] && x < y);
                       });
    }
    const auto children = std::uint32_t(nodes_.size());
    nodes_[f.node].first = children;
    nodes_[f.node].count = 0;
    nodes_.emplace_back();
    nodes_.emplace_back();
    todo.push_back({children + 1, mid, f.end, f.depth + 1});
    todo.push_back({children, f.begin, mid, f.depth + 1});
  }
}

template <bool AnyHit>
bool RayCaster::traverse(const Ray& ray, float max_distance, float min_distance, Hit* hit, int* blocker) const {
  bool found = false;
  const int static_count = int(scene_.primitives.size());
  for (std::size_t m = 0; m < scene_.movers.size(); ++m) {
    if (intersectPrimitive(scene_.movers[m], static_count + int(m), ray, min_distance, max_distance, hit)) {
      found = true;
      if (AnyHit) {
        *blocker = static_count + int(m);
        return true;
      }
    }
  }
  if (nodes_.empty()) return found;
  // Slabs as t = bound * inv - origin * inv, the near bound of each axis chosen once by the ray's direction.
  float inv[3], origin_inv[3];
  int near_is_hi[3];
  for (int k = 0; k < 3; ++k) {
    const float d = ray.direction[k];
    inv[k] = 1.0f / (std::abs(d) > 1e-20f ? d : std::copysign(1e-20f, d));  // no 0 * inf at the slabs
    origin_inv[k] = ray.origin[k] * inv[k];
    near_is_hi[k] = inv[k] < 0;
  }
  // Entry distance into a node's box within (min_distance, limit), or kMiss.
  const auto enter = [&](const Node& n, float limit) {
    const float* bounds[2] = {n.lo, n.hi};
    const auto slab = [&](int k, int side) { return bounds[side][k] * inv[k] - origin_inv[k]; };
    const float t0 = std::max(std::max(slab(0, near_is_hi[0]), slab(1, near_is_hi[1])), std::max(slab(2, near_is_hi[2]), min_distance));
    const float t1 = std::min(std::min(slab(0, 1 - near_is_hi[0]), slab(1, 1 - near_is_hi[1])), std::min(slab(2, 1 - near_is_hi[2]), limit));
    return t0 <= t1 ? t0 : kMiss;
  };
  if (enter(nodes_[0], max_distance) == kMiss) return found;
  struct Pending {
    std::uint32_t node;
    float entry;
  };
  Pending stack[kStackSize];
  int top = 0;
  std::uint32_t current = 0;
  while (true) {
    const Node& node = nodes_[current];
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const std::uint32_t p = order_[i];
        if (intersectPrimitive(scene_.primitives[p], int(p), ray, min_distance, max_distance, hit)) {
          found = true;
          if (AnyHit) {
            *blocker = int(p);
            return true;
          }
        }
      }
    } else {
      // The nearer child first; the farther one waits with its entry distance, so that it is skipped
      // once a hit closer than that has been found.
      const float tl = enter(nodes_[node.first], max_distance), tr = enter(nodes_[node.first + 1], max_distance);
      if (tl != kMiss && tr != kMiss) {
        const bool left_first = tl <= tr;
        stack[top++] = {left_first ? node.first + 1 : node.first, left_first ? tr : tl};
        current = left_first ? node.first : node.first + 1;
        continue;
      }
      if (tl != kMiss || tr != kMiss) {
        current = tl != kMiss ? node.first : node.first + 1;
        continue;
      }
    }
    do {
      if (top == 0) return found;
      --top;
    } while (stack[top].entry > max_distance);
    current = stack[top].node;
  }
}

const Primitive& RayCaster::primitive(int id) const {
  const auto static_count = int(scene_.primitives.size());
  return id < static_count ? scene_.primitives[std::size_t(id)] : scene_.movers[std::size_t(id - static_count)];
}

std::optional<Hit> RayCaster::intersect(const Ray& ray, float max_distance, float min_distance) const {
  Hit hit;
  if (!traverse<false>(ray, max_distance, min_distance, &hit, nullptr)) return std::nullopt;
  return hit;
}

bool RayCaster::occluded(const Ray& ray, float max_distance, int* last_occluder) const {
  constexpr float kMinDistance = 1e-3f;
  if (last_occluder && *last_occluder >= 0) {
    float limit = max_distance;
    if (intersectPrimitive(primitive(*last_occluder), *last_occluder, ray, kMinDistance, limit, nullptr)) return true;
  }
  int blocker = -1;
  if (!traverse<true>(ray, max_distance, kMinDistance, nullptr, &blocker)) return false;
  if (last_occluder) *last_occluder = blocker;
  return true;
}

}  // namespace raves::sim
