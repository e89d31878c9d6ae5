#pragma once
// Ray casting against a Scene: a bounding-volume hierarchy over the static primitives (median splits on the
// longest axis, which is near-optimal for the few thousand boxy primitives a scene has) plus a linear test of
// the few moving ones at the ray's time. Single precision: scenes span at most a few hundred metres.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "raves/sim/scene.hpp"

namespace raves::sim {

struct Ray {
  Eigen::Vector3f origin;
  Eigen::Vector3f direction;  ///< unit
  float time = 0.0f;          ///< seconds from the image exposure: where the movers are
};

struct Hit {
  float distance = 0.0f;
  Eigen::Vector3f normal;  ///< unit, world frame, facing the ray's origin
  Eigen::Vector2f uv;      ///< texture coordinates in metres
  int material = 0;
  int primitive = 0;       ///< static index, or primitives.size() + mover index
};

class RayCaster {
 public:
  explicit RayCaster(const Scene& scene);

  /// The nearest hit with distance in (min_distance, max_distance), if any.
  std::optional<Hit> intersect(const Ray& ray, float max_distance = 1e30f, float min_distance = 1e-4f) const;
  /// Whether anything lies on the ray before `max_distance` (shadow rays).
  bool occluded(const Ray& ray, float max_distance) const;

  const Scene& scene() const { return scene_; }

 private:
  struct Node {
    float lo[3], hi[3];
    std::uint32_t first;  ///< leaf: first index into order_; inner: index of the right child (left is next)
    std::uint32_t count;  ///< leaf: number of primitives; inner: 0
    std::uint32_t axis;
  };
  std::uint32_t build(std::uint32_t begin, std::uint32_t end, std::vector<float>& lo, std::vector<float>& hi);
  template <bool AnyHit>
  bool traverse(const Ray& ray, float max_distance, float min_distance, Hit* hit) const;

  const Scene& scene_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
};

}  // namespace raves::sim
