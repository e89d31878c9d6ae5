#pragma once
// Exact ray intersection with one analytic primitive (quad, box, cylinder, ellipsoid), in its local frame.
#include "raves/sim/ray.hpp"
#include "raves/sim/scene.hpp"

namespace raves::sim {

/// Whether `ray` meets `primitive` (displaced to the ray's time) at a distance in (min_distance, max_distance).
/// On a hit, shrinks `max_distance` to it and, when `hit` is given, fills it with `index` as the primitive id.
bool intersectPrimitive(const Primitive& primitive, int index, const Ray& ray, float min_distance, float& max_distance,
                        Hit* hit);

}  // namespace raves::sim
