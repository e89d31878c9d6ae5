#pragma once
// What a camera ray sees: the sky, or a surface lit by the sun or room lamps (hard shadows by shadow rays) and
// by hemispherical ambient light, faded by haze with distance.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "raves/sim/ray_caster.hpp"

namespace raves::sim {

constexpr int kSky = -1;      ///< Sample::id of rays that hit nothing
constexpr int kOutside = -2;  ///< Sample::id of pixels the lens does not image (outside a fisheye's circle)

struct Sample {
  Eigen::Vector3f radiance = Eigen::Vector3f::Zero();  ///< linear RGB
  int id = kOutside;                                   ///< the primitive hit, or kSky, kOutside
  std::uint32_t lit = 0;  ///< bit k: light source k (the sun first, then the lamps) reaches the surface
};

/// What blocked each light source's last shadow ray, carried from pixel to pixel: see RayCaster::occluded.
struct ShadowHints {
  explicit ShadowHints(const Scene& scene) : last_occluder(scene.lights.size() + 1, -1) {}
  std::vector<int> last_occluder;  ///< the sun first, then the lamps
};

/// Radiance along `ray`. When the ray hits `reuse->id`, the light sources that reach the surface are taken
/// from `reuse` instead of being traced (shadow caching, for sub-samples of a uniformly lit neighbourhood).
Sample shade(const RayCaster& caster, const Ray& ray, ShadowHints& hints, const Sample* reuse = nullptr);

inline float luminance(const Eigen::Vector3f& rgb) { return 0.2126f * rgb.x() + 0.7152f * rgb.y() + 0.0722f * rgb.z(); }

}  // namespace raves::sim
