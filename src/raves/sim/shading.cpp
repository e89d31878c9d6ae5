#include "raves/sim/shading.hpp"

#include <algorithm>
#include <cmath>

namespace raves::sim {
namespace {

using V3 = Eigen::Vector3f;

// The clear sky's colour from the horizon to the zenith; distant things fade towards it (haze).
V3 skyGradient(float up) {
  const V3 horizon(0.85f, 0.88f, 0.92f), zenith(0.25f, 0.42f, 0.85f);
  return up > 0 ? V3(horizon + (zenith - horizon) * std::pow(up, 0.6f)) : V3(horizon * 0.8f);
}

V3 skyRadiance(const Scene& scene, const V3& d) {
  if (!scene.has_sky) return V3::Zero();
  const float up = std::clamp(d.z(), -1.0f, 1.0f);
  V3 c = skyGradient(up);
  if (up > 0.02f) {  // clouds on a plane high above: noise in the ray's intersection with it
    const float n = fractalNoise(scene.sky_seed, d.x() / up * 0.8f, d.y() / up * 0.8f);
    const float cover = std::clamp((n - 0.5f) * 3.0f, 0.0f, 1.0f);
    c = c + (V3(1.0f, 1.0f, 1.0f) - c) * cover;
  }
  if (scene.has_sun) c += scene.sun_colour * 2.0f * std::pow(std::max(0.0f, d.dot(scene.sun_direction)), 2000.0f);
  return c * 1.1f;
}

}  // namespace

Sample shade(const RayCaster& caster, const Ray& ray, ShadowHints& hints, const Sample* reuse) {
  const Scene& scene = caster.scene();
  const auto hit = caster.intersect(ray);
  if (!hit) return {skyRadiance(scene, ray.direction), kSky};
  const SurfaceSample s = sampleMaterial(scene.materials[hit->material], hit->uv.x(), hit->uv.y());
  const V3 p = ray.origin + hit->distance * ray.direction + hit->normal * 1e-3f;
  const V3& n = hit->normal;
  const bool traced = !(reuse && reuse->id == hit->primitive);
  std::uint32_t lit = 0;
  V3 irradiance = scene.ambient * (0.65f + 0.35f * n.z());
  if (scene.has_sun) {
    const float c = n.dot(scene.sun_direction);
    const bool reaches = traced ? !caster.occluded({p, scene.sun_direction, ray.time}, 1e4f, &hints.last_occluder[0])
                                : (reuse->lit & 1u) != 0;
    if (c > 0 && reaches) {
      irradiance += scene.sun_colour * c;
      lit |= 1u;
    }
  }
  for (std::size_t k = 0; k < scene.lights.size(); ++k) {
    const PointLight& light = scene.lights[k];
    V3 to = light.position - p;
    const float d2 = to.squaredNorm(), d = std::sqrt(d2);
    to /= d;
    const float c = n.dot(to);
    if (!(c > 0)) continue;
    const std::uint32_t bit = k < 31 ? 2u << k : 0u;  // lamps beyond the mask's bits are always traced
    const bool reaches = traced || !bit ? !caster.occluded({p, to, ray.time}, d, &hints.last_occluder[k + 1])
                                        : (reuse->lit & bit) != 0;
    if (reaches) {
      irradiance += light.power * (c / std::max(d2, 0.05f));
      lit |= bit;
    }
  }
  V3 radiance = s.albedo.cwiseProduct(irradiance);
  if (scene.has_sky) {  // haze: distant things fade towards the horizon colour
    const float haze = 1.0f - std::exp(-hit->distance / 400.0f);
    radiance += (skyGradient(ray.direction.z()) * 0.88f - radiance) * haze;
  }
  return {radiance, hit->primitive, lit};
}

}  // namespace raves::sim
