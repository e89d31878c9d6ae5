#include "raves/sim/primitive_intersection.hpp"

#include <algorithm>
#include <cmath>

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

// R^T v and R v, written out: they run for every primitive a ray meets, and sanitizer builds do not inline
// Eigen's small products.
Eigen::Vector3f toLocal(const Eigen::Matrix3f& R, const Eigen::Vector3f& v) {
  return {R(0, 0) * v.x() + R(1, 0) * v.y() + R(2, 0) * v.z(), R(0, 1) * v.x() + R(1, 1) * v.y() + R(2, 1) * v.z(),
          R(0, 2) * v.x() + R(1, 2) * v.y() + R(2, 2) * v.z()};
}
Eigen::Vector3f toWorld(const Eigen::Matrix3f& R, const Eigen::Vector3f& v) {
  return {R(0, 0) * v.x() + R(0, 1) * v.y() + R(0, 2) * v.z(), R(1, 0) * v.x() + R(1, 1) * v.y() + R(1, 2) * v.z(),
          R(2, 0) * v.x() + R(2, 1) * v.y() + R(2, 2) * v.z()};
}

}  // namespace

bool intersectPrimitive(const Primitive& p, int index, const Ray& ray, float min_distance, float& max_distance, Hit* hit) {
  const Eigen::Vector3f o = toLocal(p.rotation, ray.origin - p.position - p.velocity * ray.time);
  const Eigen::Vector3f d = toLocal(p.rotation, ray.direction);
  LocalHit local;
  if (!intersectLocal(p, o, d, min_distance, max_distance, local)) return false;
  max_distance = local.t;
  if (hit) {
    Eigen::Vector3f n = toWorld(p.rotation, local.normal).normalized();
    if (n.dot(ray.direction) > 0) n = -n;
    *hit = {local.t, n, local.uv, p.material, index};
  }
  return true;
}

}  // namespace raves::sim
