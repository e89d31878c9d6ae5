#include "raves/sim/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace raves::sim {
namespace {

// Hit in the primitive's local frame: distance, local normal (unnormalised), uv.
struct LocalHit {
  float t;
  Eigen::Vector3f normal;
  Eigen::Vector2f uv;
};

bool inArc(const Primitive& p, float x, float y) {
  if (p.arc_end - p.arc_begin >= 6.2831f) return true;
  const float a = std::atan2(y, x);
  return a >= p.arc_begin && a <= p.arc_end;
}

bool intersectLocal(const Primitive& p, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float tmin, float tmax,
                    LocalHit& out) {
  const Eigen::Vector3f& s = p.size;
  switch (p.shape) {
    case Shape::Quad: {
      if (std::abs(d.z()) < 1e-12f) return false;
      const float t = -o.z() / d.z();
      if (!(t > tmin && t < tmax)) return false;
      const float x = o.x() + t * d.x(), y = o.y() + t * d.y();
      if (std::abs(x) > s.x() || std::abs(y) > s.y()) return false;
      out = {t, Eigen::Vector3f(0, 0, 1), Eigen::Vector2f(x, y)};
      return true;
    }
    case Shape::Box: {
      float t0 = -1e30f, t1 = 1e30f;
      int axis0 = 0, axis1 = 0;
      for (int k = 0; k < 3; ++k) {
        const float inv = 1.0f / d[k];
        float a = (-s[k] - o[k]) * inv, b = (s[k] - o[k]) * inv;
        if (a > b) std::swap(a, b);
        if (a > t0) t0 = a, axis0 = k;
        if (b < t1) t1 = b, axis1 = k;
      }
      if (t0 > t1) return false;
      float t;
      int axis;
      if (t0 > tmin) t = t0, axis = axis0;
      else t = t1, axis = axis1;  // from inside: the far wall
      if (!(t > tmin && t < tmax)) return false;
      const Eigen::Vector3f q = o + t * d;
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = q[axis] > 0 ? 1.0f : -1.0f;
      const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
      out = {t, n, Eigen::Vector2f(q[u], q[v])};
      return true;
    }
    case Shape::Cylinder: {
      bool found = false;
      const float r = s.x(), h = s.z();
      const float a = d.x() * d.x() + d.y() * d.y();
      if (a > 1e-12f) {
        const float b = o.x() * d.x() + o.y() * d.y();
        const float c = o.x() * o.x() + o.y() * o.y() - r * r;
        const float disc = b * b - a * c;
        if (disc >= 0) {
          const float sq = std::sqrt(disc);
          for (float t : {(-b - sq) / a, (-b + sq) / a}) {
            if (!(t > tmin && t < tmax)) continue;
            const Eigen::Vector3f q = o + t * d;
            if (q.z() < 0 || q.z() > h || !inArc(p, q.x(), q.y())) continue;
            out = {t, Eigen::Vector3f(q.x(), q.y(), 0), Eigen::Vector2f(std::atan2(q.y(), q.x()) * r, q.z())};
            tmax = t;
            found = true;
            break;
          }
        }
      }
      if (p.caps && std::abs(d.z()) > 1e-12f) {
        for (float zc : {0.0f, h}) {
          const float t = (zc - o.z()) / d.z();
          if (!(t > tmin && t < tmax)) continue;
          const float x = o.x() + t * d.x(), y = o.y() + t * d.y();
          if (x * x + y * y > r * r) continue;
          out = {t, Eigen::Vector3f(0, 0, zc > 0 ? 1.0f : -1.0f), Eigen::Vector2f(x, y)};
          tmax = t;
          found = true;
        }
      }
      return found;
    }
    case Shape::Ellipsoid: {
      const Eigen::Vector3f os = o.cwiseQuotient(s), ds = d.cwiseQuotient(s);
      const float a = ds.squaredNorm(), b = os.dot(ds), c = os.squaredNorm() - 1.0f;
      const float disc = b * b - a * c;
      if (disc < 0) return false;
      const float sq = std::sqrt(disc);
      float t = (-b - sq) / a;
      if (!(t > tmin)) t = (-b + sq) / a;
      if (!(t > tmin && t < tmax)) return false;
      const Eigen::Vector3f q = o + t * d;
      out = {t, q.cwiseQuotient(s.cwiseProduct(s)), Eigen::Vector2f(std::atan2(q.y(), q.x()) * s.x(), q.z())};
      return true;
    }
  }
  return false;
}

// Tests one primitive; on a hit closer than *max_distance fills `hit` and shrinks *max_distance.
bool testPrimitive(const Primitive& p, int index, const Ray& ray, float min_distance, float& max_distance, Hit* hit) {
  const Eigen::Vector3f origin = ray.origin - p.position - p.velocity * ray.time;
  const Eigen::Vector3f o = p.rotation.transpose() * origin, d = p.rotation.transpose() * ray.direction;
  LocalHit local;
  if (!intersectLocal(p, o, d, min_distance, max_distance, local)) return false;
  max_distance = local.t;
  if (hit) {
    Eigen::Vector3f n = (p.rotation * local.normal).normalized();
    if (n.dot(ray.direction) > 0) n = -n;
    *hit = {local.t, n, local.uv, p.material, index};
  }
  return true;
}

}  // namespace

RayCaster::RayCaster(const Scene& scene) : scene_(scene) {
  const auto n = std::uint32_t(scene.primitives.size());
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  std::vector<float> lo(3 * std::size_t(n)), hi(3 * std::size_t(n));
  for (std::uint32_t i = 0; i < n; ++i) {
    Eigen::Vector3f a, b;
    primitiveBounds(scene.primitives[i], a, b);
    for (int k = 0; k < 3; ++k) lo[3 * i + k] = a[k], hi[3 * i + k] = b[k];
  }
  nodes_.reserve(2 * std::size_t(n) + 1);
  if (n > 0) build(0, n, lo, hi);
}

std::uint32_t RayCaster::build(std::uint32_t begin, std::uint32_t end, std::vector<float>& lo, std::vector<float>& hi) {
  const auto index = std::uint32_t(nodes_.size());
  nodes_.push_back({});
  Node node{};
  for (int k = 0; k < 3; ++k) node.lo[k] = 1e30f, node.hi[k] = -1e30f;
  float clo[3] = {1e30f, 1e30f, 1e30f}, chi[3] = {-1e30f, -1e30f, -1e30f};
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint32_t p = order_[i];
    for (int k = 0; k < 3; ++k) {
      node.lo[k] = std::min(node.lo[k], lo[3 * p + k]);
      node.hi[k] = std::max(node.hi[k], hi[3 * p + k]);
      const float c = lo[3 * p + k] + hi[3 * p + k];
      clo[k] = std::min(clo[k], c);
      chi[k] = std::max(chi[k], c);
    }
  }
  if (end - begin <= 2) {
    node.first = begin;
    node.count = end - begin;
    nodes_[index] = node;
    return index;
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) {
                     const float ca = lo[3 * a + axis] + hi[3 * a + axis], cb = lo[3 * b + axis] + hi[3 * b + axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  build(begin, mid, lo, hi);
  node.first = build(mid, end, lo, hi);
  node.count = 0;
  node.axis = std::uint32_t(axis);
  nodes_[index] = node;
  return index;
}

template <bool AnyHit>
bool RayCaster::traverse(const Ray& ray, float max_distance, float min_distance, Hit* hit) const {
  bool found = false;
  for (std::size_t m = 0; m < scene_.movers.size(); ++m) {
    if (testPrimitive(scene_.movers[m], int(scene_.primitives.size() + m), ray, min_distance, max_distance, hit)) {
      found = true;
      if (AnyHit) return true;
    }
  }
  if (nodes_.empty()) return found;
  float inv[3];
  for (int k = 0; k < 3; ++k) inv[k] = 1.0f / ray.direction[k];
  const float o[3] = {ray.origin.x(), ray.origin.y(), ray.origin.z()};
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    float t0 = min_distance, t1 = max_distance;
    bool miss = false;
    for (int k = 0; k < 3; ++k) {
      float a = (node.lo[k] - o[k]) * inv[k], b = (node.hi[k] - o[k]) * inv[k];
      if (a > b) std::swap(a, b);
      t0 = a > t0 ? a : t0;
      t1 = b < t1 ? b : t1;
      if (t0 > t1) {
        miss = true;
        break;
      }
    }
    if (miss) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const std::uint32_t p = order_[i];
        if (testPrimitive(scene_.primitives[p], int(p), ray, min_distance, max_distance, hit)) {
          found = true;
          if (AnyHit) return true;
        }
      }
      continue;
    }
    // Visit the child on the ray's side first so that the far one is usually culled by the shrunk distance.
    const std::uint32_t left = std::uint32_t(&node - nodes_.data()) + 1, right = node.first;
    if (inv[node.axis] < 0) {
      stack[top++] = left;
      stack[top++] = right;
    } else {
      stack[top++] = right;
      stack[top++] = left;
    }
  }
  return found;
}

std::optional<Hit> RayCaster::intersect(const Ray& ray, float max_distance, float min_distance) const {
  Hit hit;
  if (!traverse<false>(ray, max_distance, min_distance, &hit)) return std::nullopt;
  return hit;
}

bool RayCaster::occluded(const Ray& ray, float max_distance) const {
  return traverse<true>(ray, max_distance, 1e-3f, nullptr);
}

}  // namespace raves::sim
