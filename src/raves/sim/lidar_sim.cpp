#include "raves/sim/lidar_sim.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "raves/sim/random.hpp"

namespace raves::sim {
namespace {

struct Return {
  float range = 0;
  float energy = 0;     ///< relative received power (reflectivity * incidence / range^2, scaled to max range)
  float intensity = 0;  ///< reported intensity before noise
};

Return castOne(const RayCaster& caster, const LidarModel& m, const Ray& ray) {
  Return r;
  const auto hit = caster.intersect(ray, float(m.max_range * 1.5), float(m.min_range));
  if (!hit) return r;
  const Material& mat = caster.scene().materials[hit->material];
  const SurfaceSample s = sampleMaterial(mat, hit->uv.x(), hit->uv.y());
  const float cosine = std::max(0.0f, -hit->normal.dot(ray.direction));
  const float range_ratio = float(m.max_range) / hit->distance;
  // Retro-reflectors send light back towards the source at almost any incidence.
  const float incidence = mat.retro ? std::pow(cosine, 0.2f) : cosine;
  r.range = hit->distance;
  r.energy = s.reflectivity * incidence * range_ratio * range_ratio;
  // Intensity falls off with range beyond what the sensor's calibration compensates (half at 40% of max range).
  const float falloff = 1.0f / (1.0f + std::pow(hit->distance / float(0.4 * m.max_range), 2.0f));
  if (mat.retro)
    r.intensity = kMaxDiffuseIntensity + 155.0f * std::min(1.0f, (s.reflectivity - 1.0f) / 1.5f) * incidence * falloff;
  else
    r.intensity = kMaxDiffuseIntensity * s.reflectivity * (0.3f + 0.7f * incidence) * falloff;
  return r;
}

}  // namespace

PointCloud simulateLidar(const RayCaster& caster, const LidarModel& m,
                         const std::function<Eigen::Isometry3d(double)>& pose, double t_begin, double t_end,
                         double clock_offset, const LidarSimOptions& options) {
  const std::vector<Emission> shots = emissions(m, t_begin, t_end);
  struct Point {
    Eigen::Vector3f p;
    float intensity;
    bool valid = false;
  };
  std::vector<Point> results(shots.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, shots.size(), 1024), [&](const tbb::blocked_range<std::size_t>& range) {
    double pose_time = -1e300;
    Eigen::Matrix3f R = Eigen::Matrix3f::Identity();
    Eigen::Vector3f origin = Eigen::Vector3f::Zero();
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const Emission& e = shots[i];
      if (e.time != pose_time) {  // the beams of a spinning column share one pose
        const Eigen::Isometry3d T = pose(e.time + clock_offset);
        R = T.linear().cast<float>();
        origin = T.translation().cast<float>();
        pose_time = e.time;
      }
      const std::uint64_t h = hash64(options.seed, std::uint64_t(std::llround(e.time * 1e7)), e.ring);
      Ray ray{origin, R * e.direction, float(e.time + clock_offset)};
      Return main = castOne(caster, m, ray);
      float range_m = main.range, energy = main.energy, intensity = main.intensity;
      if (options.mixed_points) {
        // Four rays on the rim of the footprint. Where they see different depths the sensor's waveform
        // holds both echoes and reports a range between them, weighted by their energy: a mixed point.
        const Eigen::Vector3f a = e.direction.unitOrthogonal(), b = e.direction.cross(a);
        const float r = 0.5f * float(m.beam_divergence_rad);
        float sum_e = main.energy * 2, sum_re = main.energy * 2 * main.range, near = main.range > 0 ? main.range : 1e30f, far = main.range;
        for (const Eigen::Vector3f& offset : {a, Eigen::Vector3f(-a), b, Eigen::Vector3f(-b)}) {
          Ray sub{origin, (R * (e.direction + r * offset)).normalized(), ray.time};
          const Return s = castOne(caster, m, sub);
          if (s.range <= 0) continue;
          sum_e += s.energy;
          sum_re += s.energy * s.range;
          near = std::min(near, s.range);
          far = std::max(far, s.range);
        }
        if (far - near > 0.1f && sum_e > 0) {
          range_m = sum_re / sum_e;
          energy = sum_e / 6;
        }
      }
      if (range_m <= 0) continue;
      const float snr = energy;  // 1 at max range for a white perpendicular target
      bool detected;
      if (options.random_dropouts) {
        const float t = std::clamp((snr - 0.03f) / 0.17f, 0.0f, 1.0f);
        detected = toUnit(hash64(h, 1)) < t * t * (3 - 2 * t) && toUnit(hash64(h, 2)) > 0.003;
      } else {
        detected = snr > 0.1f;
      }
      if (!detected || range_m > m.max_range) continue;
      if (options.range_noise) {
        range_m += float(m.range_noise_m * toGaussian(hash64(h, 3)));
        intensity += float(1.5 * toGaussian(hash64(h, 4)));
      }
      results[i] = {e.direction * range_m, std::clamp(std::round(intensity), 0.0f, 255.0f), true};
    }
  });
  PointCloud cloud;
  cloud.points.reserve(shots.size());
  for (std::size_t i = 0; i < shots.size(); ++i) {
    if (!results[i].valid) continue;
    cloud.points.push_back(results[i].p);
    cloud.intensity.push_back(results[i].intensity);
    cloud.ring.push_back(shots[i].ring);
    cloud.time.push_back(shots[i].time - t_begin);
  }
  return cloud;
}

}  // namespace raves::sim
