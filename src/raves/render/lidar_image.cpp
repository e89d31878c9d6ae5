#include "raves/render/lidar_image.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "raves/render/projection.hpp"

namespace raves {
namespace {

constexpr std::size_t kGrain = 8192;
// Positive floats order like their bit patterns, so the z-buffer is an atomic minimum on integers.
const std::uint32_t kNoDepth = std::bit_cast<std::uint32_t>(std::numeric_limits<float>::infinity());

std::vector<Eigen::Vector2i> discOffsets(int radius) {
  std::vector<Eigen::Vector2i> offsets;
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx)
      if (dx * dx + dy * dy <= radius * radius) offsets.emplace_back(dx, dy);
  return offsets;
}

// Calls f(pixel index) for every pixel of point i's splat that lies in the image.
template <typename F>
void forEachSplatPixel(const ProjectedCloud& projected, std::size_t i, const std::vector<Eigen::Vector2i>& disc,
                       int width, int height, F&& f) {
  const Eigen::Vector2i c = projected.nearestPixel(i);
  for (const Eigen::Vector2i& d : disc) {
    const int x = c.x() + d.x(), y = c.y() + d.y();
    if (x >= 0 && y >= 0 && x < width && y < height) f(std::size_t(y) * width + x);
  }
}

// Sensors write intensity as 0..1 (KITTI), 0..255 (Velodyne, nuScenes) or 16-bit reflectivity (Ouster);
// dividing by the range the maximum falls in brings all of them to 0..1 without a per-scan stretch.
float intensityScale(const PointCloud& cloud) {
  const float max = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, cloud.intensity.size(), kGrain), 0.0f,
      [&](const tbb::blocked_range<std::size_t>& block, float m) {
        for (std::size_t i = block.begin(); i != block.end(); ++i) m = std::max(m, cloud.intensity[i]);
        return m;
      },
      [](float a, float b) { return std::max(a, b); });
  if (max <= 1.0f) return 1.0f;
  if (max <= 255.0f) return 255.0f;
  return max;
}

void normalise(ImageF& intensity, const ImageF& depth, IntensityNormalisation mode) {
  if (mode == IntensityNormalisation::None) return;
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  for (std::size_t i = 0; i < intensity.data.size(); ++i)
    if (depth.data[i] > 0) lo = std::min(lo, intensity.data[i]), hi = std::max(hi, intensity.data[i]);
  if (lo > hi) return;  // no pixel has a point
  if (hi - lo <= 0.0f) {
    // A constant image carries no contrast; mid grey keeps its pixels distinguishable from empty ones.
    for (std::size_t i = 0; i < intensity.data.size(); ++i)
      if (depth.data[i] > 0) intensity.data[i] = 0.5f;
    return;
  }
  const float span = hi - lo;
  if (mode == IntensityNormalisation::MinMax) {
    for (std::size_t i = 0; i < intensity.data.size(); ++i)
      if (depth.data[i] > 0) intensity.data[i] = (intensity.data[i] - lo) / span;
    return;
  }
  // Histogram equalisation: each pixel becomes the fraction of non-empty pixels at or below its value, so the
  // few retro-reflectors that dominate a min-max stretch no longer flatten everything else to black.
  constexpr int kBins = 4096;
  auto bin = [&](float v) { return std::min(kBins - 1, int((v - lo) / span * kBins)); };
  std::vector<std::uint32_t> histogram(kBins, 0);
  std::size_t count = 0;
  for (std::size_t i = 0; i < intensity.data.size(); ++i)
    if (depth.data[i] > 0) ++histogram[bin(intensity.data[i])], ++count;
  std::vector<float> cdf(kBins);
  std::size_t cumulative = 0;
  for (int b = 0; b < kBins; ++b) cdf[b] = float(double(cumulative += histogram[b]) / double(count));
  for (std::size_t i = 0; i < intensity.data.size(); ++i)
    if (depth.data[i] > 0) intensity.data[i] = cdf[bin(intensity.data[i])];
}

// Fills each empty pixel with the mean of the nearest surface among its neighbours (those within the occlusion
// margin of the nearest one), so that filling does not blend foreground into background across a depth edge.
void fillHoles(LidarImage& image, int radius, double margin) {
  const ImageF depth = image.depth, intensity = image.intensity;  // read the unfilled image only
  const int w = depth.width, h = depth.height;
  const auto disc = discOffsets(radius);
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        if (depth.at(x, y) > 0) continue;
        float nearest = std::numeric_limits<float>::infinity();
        for (const auto& d : disc)
          if (depth.contains(x + d.x(), y + d.y()) && depth.at(x + d.x(), y + d.y()) > 0)
            nearest = std::min(nearest, depth.at(x + d.x(), y + d.y()));
        if (!std::isfinite(nearest)) continue;
        const float limit = float(nearest * (1.0 + margin));
        double sum_i = 0, sum_d = 0;
        int n = 0;
        for (const auto& d : disc) {
          if (!depth.contains(x + d.x(), y + d.y())) continue;
          const float z = depth.at(x + d.x(), y + d.y());
          if (z > 0 && z <= limit) sum_i += intensity.at(x + d.x(), y + d.y()), sum_d += z, ++n;
        }
        image.intensity.at(x, y) = float(sum_i / n);
        image.depth.at(x, y) = float(sum_d / n);
      }
  });
}

}  // namespace

LidarImage renderLidarImage(const PointCloud& cloud, const CameraModel& camera, const Eigen::Isometry3d& T_camera_lidar,
                            const LidarImageOptions& options) {
  if (options.splat_radius < 0 || options.fill_holes_radius < 0 || !(options.occlusion_margin >= 0))
    throw std::invalid_argument("renderLidarImage: radii and occlusion margin must not be negative");
  const int w = camera.width(), h = camera.height();
  const std::size_t n = cloud.size(), pixels = std::size_t(w) * h;
  const auto disc = discOffsets(options.splat_radius);
  if (n * disc.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("renderLidarImage: too many points for 32-bit indices");

  const ProjectedCloud projected = projectCloud(cloud, camera, T_camera_lidar, options.min_depth, options.max_depth);
  const tbb::blocked_range<std::size_t> all_points(0, n, kGrain);

  // Pass 1: z-buffer, the nearest range per pixel over every splat covering it.
  std::vector<std::uint32_t> zbuffer(pixels, kNoDepth);
  tbb::parallel_for(all_points, [&](const tbb::blocked_range<std::size_t>& block) {
    for (std::size_t i = block.begin(); i != block.end(); ++i) {
      if (!projected.visible(i)) continue;
      const std::uint32_t bits = std::bit_cast<std::uint32_t>(projected.range[i]);
      forEachSplatPixel(projected, i, disc, w, h, [&](std::size_t q) {
        std::atomic_ref<std::uint32_t> z(zbuffer[q]);
        std::uint32_t current = z.load(std::memory_order_relaxed);
        while (bits < current && !z.compare_exchange_weak(current, bits, std::memory_order_relaxed)) {
        }
      });
    }
  });
  const auto keptAt = [&](std::size_t i, std::size_t q) {
    return projected.range[i] <= std::bit_cast<float>(zbuffer[q]) * float(1.0 + options.occlusion_margin);
  };

  // Pass 2: count the unoccluded points per pixel, then place them (compressed rows).
  LidarImage image;
  image.offsets.assign(pixels + 1, 0);
  tbb::parallel_for(all_points, [&](const tbb::blocked_range<std::size_t>& block) {
    for (std::size_t i = block.begin(); i != block.end(); ++i)
      if (projected.visible(i))
        forEachSplatPixel(projected, i, disc, w, h, [&](std::size_t q) {
          if (keptAt(i, q)) std::atomic_ref<std::uint32_t>(image.offsets[q + 1]).fetch_add(1, std::memory_order_relaxed);
        });
  });
  std::inclusive_scan(image.offsets.begin(), image.offsets.end(), image.offsets.begin());
  image.point_indices.resize(image.offsets.back());
  std::vector<std::uint32_t> cursor(image.offsets.begin(), image.offsets.end() - 1);
  tbb::parallel_for(all_points, [&](const tbb::blocked_range<std::size_t>& block) {
    for (std::size_t i = block.begin(); i != block.end(); ++i)
      if (projected.visible(i))
        forEachSplatPixel(projected, i, disc, w, h, [&](std::size_t q) {
          if (keptAt(i, q))
            image.point_indices[std::atomic_ref<std::uint32_t>(cursor[q]).fetch_add(1, std::memory_order_relaxed)] =
                std::uint32_t(i);
        });
  });

  // Pass 3, per pixel: sort nearest first (ties by index, so the order never depends on thread timing),
  // then depth from the nearest point and intensity as the mean of the unoccluded ones.
  const bool has_intensity = cloud.hasIntensity();
  const float scale = has_intensity ? intensityScale(cloud) : 1.0f;
  const double near = std::max(options.min_depth, 1e-3);
  image.intensity = ImageF(w, h);
  image.depth = ImageF(w, h);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pixels, 4096), [&](const tbb::blocked_range<std::size_t>& block) {
    for (std::size_t q = block.begin(); q != block.end(); ++q) {
      const auto first = image.point_indices.begin() + image.offsets[q];
      const auto last = image.point_indices.begin() + image.offsets[q + 1];
      if (first == last) continue;
      std::sort(first, last, [&](std::uint32_t a, std::uint32_t b) {
        return projected.range[a] != projected.range[b] ? projected.range[a] < projected.range[b] : a < b;
      });
      double sum = 0;
      for (auto it = first; it != last; ++it)
        // Without an intensity channel, inverse range stands in (scaled by the near limit to stay in 0..1):
        // its edges are the depth discontinuities, which a camera image also shows.
        sum += has_intensity ? std::clamp(cloud.intensity[*it] / scale, 0.0f, 1.0f)
                             : std::min(1.0, near / projected.range[*it]);
      image.intensity.data[q] = float(sum / double(last - first));
      image.depth.data[q] = projected.range[*first];
    }
  });

  normalise(image.intensity, image.depth, options.normalisation);
  if (options.fill_holes_radius > 0) fillHoles(image, options.fill_holes_radius, options.occlusion_margin);
  return image;
}

}  // namespace raves
