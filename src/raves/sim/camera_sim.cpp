#include "raves/sim/camera_sim.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "raves/core/error.hpp"
#include "raves/sim/random.hpp"

namespace raves::sim {
namespace {

using V3 = Eigen::Vector3f;

constexpr int kSky = -1;       // primitive id of rays that hit nothing
constexpr int kOutside = -2;   // pixels the lens does not image (outside a fisheye's circle)

struct Sample {
  V3 radiance;
  int id;
};

V3 skyRadiance(const Scene& scene, const V3& d) {
  if (!scene.has_sky) return V3::Zero();
  const float up = std::clamp(d.z(), -1.0f, 1.0f);
  const V3 horizon(0.85f, 0.88f, 0.92f), zenith(0.25f, 0.42f, 0.85f);
  V3 c = up > 0 ? V3(horizon + (zenith - horizon) * std::pow(up, 0.6f)) : V3(horizon * 0.8f);
  if (up > 0.02f) {  // clouds on a plane high above: noise in the ray's intersection with it
    const float n = fractalNoise(scene.sky_seed, d.x() / up * 0.8f, d.y() / up * 0.8f);
    const float cover = std::clamp((n - 0.5f) * 3.0f, 0.0f, 1.0f);
    c = c + (V3(1.0f, 1.0f, 1.0f) - c) * cover;
  }
  if (scene.has_sun) c += scene.sun_colour * 2.0f * std::pow(std::max(0.0f, d.dot(scene.sun_direction)), 2000.0f);
  return c * 1.1f;
}

Sample shade(const RayCaster& caster, const Ray& ray) {
  const Scene& scene = caster.scene();
  const auto hit = caster.intersect(ray);
  if (!hit) return {skyRadiance(scene, ray.direction), kSky};
  const SurfaceSample s = sampleMaterial(scene.materials[hit->material], hit->uv.x(), hit->uv.y());
  const V3 p = ray.origin + hit->distance * ray.direction + hit->normal * 1e-3f;
  const V3& n = hit->normal;
  V3 irradiance = scene.ambient * (0.65f + 0.35f * n.z());
  if (scene.has_sun) {
    const float c = n.dot(scene.sun_direction);
    if (c > 0 && !caster.occluded({p, scene.sun_direction, ray.time}, 1e4f)) irradiance += scene.sun_colour * c;
  }
  for (const PointLight& light : scene.lights) {
    V3 to = light.position - p;
    const float d2 = to.squaredNorm(), d = std::sqrt(d2);
    to /= d;
    const float c = n.dot(to);
    if (c > 0 && !caster.occluded({p, to, ray.time}, d)) irradiance += light.power * (c / std::max(d2, 0.05f));
  }
  V3 radiance = s.albedo.cwiseProduct(irradiance);
  if (scene.has_sky) {  // haze: distant things fade towards the horizon colour
    const float haze = 1.0f - std::exp(-hit->distance / 400.0f);
    radiance += (skyRadiance(scene, ray.direction) * 0.8f - radiance) * haze;
  }
  return {radiance, hit->primitive};
}

float luminance(const V3& c) { return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z(); }

}  // namespace

CameraKind parseCameraKind(const std::string& name) {
  if (name == "pinhole") return CameraKind::Pinhole;
  if (name == "fullframe") return CameraKind::Fullframe;
  if (name == "fisheye") return CameraKind::Fisheye;
  throw InputError("--camera", "unknown camera '" + name + "' (pinhole, fullframe, fisheye)");
}

std::string cameraKindName(CameraKind kind) {
  switch (kind) {
    case CameraKind::Pinhole: return "pinhole";
    case CameraKind::Fullframe: return "fullframe";
    case CameraKind::Fisheye: return "fisheye";
  }
  return "";
}

std::unique_ptr<CameraModel> makeCamera(CameraKind kind, double image_scale, std::optional<int> width) {
  std::unique_ptr<CameraModel> native;
  switch (kind) {
    case CameraKind::Pinhole:
      native = std::make_unique<PinholeCamera>(1280, 720, 914.0, 912.5, 641.3, 357.8,
                                               std::vector<double>{-0.12, 0.045, 0.0006, -0.0004, -0.006});
      break;
    case CameraKind::Fullframe:
      native = std::make_unique<PinholeCamera>(6000, 4000, 5833.0, 5833.0, 3004.5, 1996.0,
                                               std::vector<double>{-0.05, 0.02, 0.0002, 0.0001, 0.0});
      break;
    case CameraKind::Fisheye:
      // Equidistant: r = f theta, with the 190 deg circle just inside the image height.
      native = std::make_unique<FisheyeCamera>(1280, 1024, 305.0, 305.0, 639.5, 511.5,
                                               std::vector<double>{0.02, -0.004, 0.0005, 0.0}, 95.0 * std::numbers::pi / 180);
      break;
  }
  const double scale = width ? double(*width) / native->width() : image_scale;
  if (!(scale > 0) || scale > 4) throw InputError("--image-scale", "must be in (0, 4]");
  if (scale == 1.0) return native;
  return native->scaled(scale);
}

ImageU8 renderImage(const RayCaster& caster, const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                    const CameraSimOptions& options) {
  const int W = camera.width(), H = camera.height();
  const Eigen::Matrix3f R = T_world_camera.linear().cast<float>();
  const V3 origin = T_world_camera.translation().cast<float>();
  const float time = float(options.time);
  auto sampleAt = [&](double x, double y) -> Sample {
    const auto bearing = camera.unproject(Eigen::Vector2d(x, y));
    if (!bearing) return {V3::Zero(), kOutside};
    return shade(caster, {origin, (R * bearing->cast<float>()).normalized(), time});
  };

  // Pass 1: one ray per pixel centre.
  std::vector<Sample> first(std::size_t(W) * H);
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) first[std::size_t(y) * W + x] = sampleAt(x, y);
  });

  // Auto-exposure: the log-average luminance maps to mid-grey, as a camera's metering would.
  double log_sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < first.size(); i += 97) {
    if (first[i].id == kOutside) continue;
    log_sum += std::log(1e-4 + luminance(first[i].radiance));
    ++count;
  }
  const float exposure = float(0.09 / std::exp(count ? log_sum / double(count) : 0.0) * std::exp2(options.exposure_ev));

  // Pass 2: supersample edges, then expose, vignette, add noise and quantise.
  ImageU8 image(W, H, 3);
  const double cx = 0.5 * (W - 1), cy = 0.5 * (H - 1), rmax2 = cx * cx + cy * cy;
  const float vignette_strength = camera.name() == "fisheye" ? 0.45f : 0.3f;
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      const Sample& c = first[std::size_t(y) * W + x];
      V3 radiance = c.radiance;
      if (c.id != kOutside) {
        bool edge = false;
        const float lc = luminance(c.radiance);
        for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
          const Sample& n = first[std::size_t(ny) * W + nx];
          const float ln = luminance(n.radiance);
          if (n.id != c.id || std::max(lc, ln) > 1.3f * std::min(lc, ln) + 1e-3f) {
            edge = true;
            break;
          }
        }
        if (edge) {
          radiance = V3::Zero();
          for (double oy : {-0.25, 0.25})
            for (double ox : {-0.25, 0.25}) radiance += 0.25f * sampleAt(x + ox, y + oy).radiance;
        }
      }
      float gain = exposure;
      if (options.vignetting) {
        const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / rmax2;
        gain *= float(1.0 - vignette_strength * r2);
      }
      const std::uint64_t h = hash64(options.seed, std::uint64_t(y) * W + x);
      for (int k = 0; k < 3; ++k) {
        float v = radiance[k] * gain;
        if (options.noise) {  // shot noise grows with the signal, read noise is constant
          v += float(std::sqrt(std::max(v, 0.0f) * 0.0015f + 0.0025f * 0.0025f) * toGaussian(hash64(h, k)));
        }
        v = std::clamp(v, 0.0f, 1.0f);
        const float encoded = std::pow(v, 1.0f / 2.2f);  // display gamma
        image.at(x, y, 2 - k) = std::uint8_t(std::lround(encoded * 255.0f));  // BGR
      }
    }
  });
  return image;
}

}  // namespace raves::sim
