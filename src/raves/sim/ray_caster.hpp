#pragma once
// Ray casting against a Scene: a bounding-volume hierarchy over the static primitives plus a linear test of
// the few moving ones at the ray's time. The hierarchy is built by the surface-area heuristic over binned
// centroids, with one more kind of split that sets the largest primitives apart: ground planes, walls and
// facades span the whole scene, and a node holding one of them would be entered by every ray. Single
// precision: scenes span at most a few hundred metres.
#include <cstdint>
#include <optional>
#include <vector>

#include "raves/sim/ray.hpp"
#include "raves/sim/scene.hpp"

namespace raves::sim {

class RayCaster {
 public:
  explicit RayCaster(const Scene& scene);

  /// The nearest hit with distance in (min_distance, max_distance), if any.
  std::optional<Hit> intersect(const Ray& ray, float max_distance = 1e30f, float min_distance = 1e-4f) const;
  /// Whether anything lies on the ray before `max_distance` (shadow rays). `last_occluder`, when given, is
  /// tested first and then set to what blocked this ray: neighbouring shadow rays are mostly blocked by the
  /// same primitive, and since any blocker gives the same answer the result does not depend on the hint.
  bool occluded(const Ray& ray, float max_distance, int* last_occluder = nullptr) const;

  const Scene& scene() const { return scene_; }

 private:
  struct Node {
    float lo[3];
    std::uint32_t first;  ///< leaf: first index into order_; inner: index of the first of two adjacent children
    float hi[3];
    std::uint32_t count;  ///< leaf: number of primitives; inner: 0
  };
  struct Build;
  void build(Build& b, std::uint32_t node, std::uint32_t begin, std::uint32_t end);
  const Primitive& primitive(int id) const;
  template <bool AnyHit>
  bool traverse(const Ray& ray, float max_distance, float min_distance, Hit* hit, int* blocker) const;

  const Scene& scene_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
};

}  // namespace raves::sim
