#include "raves/sim/camera_sim.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "raves/core/error.hpp"
#include "raves/sim/bearing_grid.hpp"
#include "raves/sim/sensor_response.hpp"
#include "raves/sim/shading.hpp"

namespace raves::sim {
namespace {

// Rays through pixel positions, shaded.
class PixelSampler {
 public:
  PixelSampler(const RayCaster& caster, const CameraModel& camera, const Eigen::Isometry3d& T_world_camera, double time)
      : caster_(caster), bearings_(camera), R_(T_world_camera.linear().cast<float>()),
        origin_(T_world_camera.translation().cast<float>()), time_(float(time)) {}

  Sample operator()(double x, double y, ShadowHints& hints, const Sample* reuse = nullptr) const {
    const auto bearing = bearings_(x, y);
    if (!bearing) return {};
    return shade(caster_, {origin_, R_ * *bearing, time_}, hints, reuse);  // unit: R_ is a rotation
  }
  const Scene& scene() const { return caster_.scene(); }

 private:
  const RayCaster& caster_;
  const BearingGrid bearings_;
  const Eigen::Matrix3f R_;
  const Eigen::Vector3f origin_;
  const float time_;
};

// Auto-exposure: the log-average luminance of every 97th pixel maps to mid-grey, as a camera's metering would.
float meteredExposure(const PixelSampler& sample, int width, int height, double exposure_ev) {
  constexpr std::size_t kStride = 97;
  std::vector<float> metered((std::size_t(width) * height + kStride - 1) / kStride);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, metered.size(), 256), [&](const tbb::blocked_range<std::size_t>& r) {
    ShadowHints hints(sample.scene());
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const std::size_t pixel = i * kStride;
      const Sample s = sample(double(pixel % width), double(pixel / width), hints);
      metered[i] = s.id == kOutside ? std::numeric_limits<float>::quiet_NaN() : std::log(1e-4f + luminance(s.radiance));
    }
  });
  double log_sum = 0;
  std::size_t count = 0;
  for (const float m : metered)  // in order, so that the sum does not depend on the schedule
    if (!std::isnan(m)) log_sum += m, ++count;
  return float(0.09 / std::exp(count ? log_sum / double(count) : 0.0) * std::exp2(exposure_ev));
}

// A pixel's radiance: its centre sample, or on edges (a neighbour shows another primitive, another set of lights
// or a strong change of brightness) the mean of 2 x 2 sub-samples. `at` gives the centre samples of the pixel
// and its four neighbours; sub-samples reuse the pixel's lighting when all five are lit alike.
template <typename CentreSample>
Eigen::Vector3f pixelRadiance(const PixelSampler& sample, int x, int y, int width, int height, const CentreSample& at,
                              ShadowHints& hints) {
  const Sample& c = at(x, y);
  if (c.id == kOutside) return c.radiance;
  bool edge = false, uniformly_lit = true;
  const float lc = luminance(c.radiance);
  for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
    const int nx = x + dx, ny = y + dy;
    if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
    const Sample& n = at(nx, ny);
    const float ln = luminance(n.radiance);
    uniformly_lit = uniformly_lit && n.lit == c.lit;
    edge = edge || n.id != c.id || n.lit != c.lit || std::max(lc, ln) > 1.3f * std::min(lc, ln) + 1e-3f;
  }
  if (!edge) return c.radiance;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (double oy : {-0.25, 0.25})
    for (double ox : {-0.25, 0.25}) sum += sample(x + ox, y + oy, hints, uniformly_lit ? &c : nullptr).radiance;
  return 0.25f * sum;
}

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
  // A width may ask for more than --image-scale's range: a 24-megapixel image of the 1280-wide pinhole is 5.1x.
  const int max_width = 8 * native->width();
  if (width && (*width <= 0 || *width > max_width))
    throw InputError("--width", "must be in [1, " + std::to_string(max_width) + "] for this camera");
  if (!width && (!(image_scale > 0) || image_scale > 4)) throw InputError("--image-scale", "must be in (0, 4]");
  const double scale = width ? double(*width) / native->width() : image_scale;
  if (scale == 1.0) return native;
  return native->scaled(scale);
}

ImageU8 renderImage(const RayCaster& caster, const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                    const CameraSimOptions& options) {
  const int W = camera.width(), H = camera.height();
  const PixelSampler sample(caster, camera, T_world_camera, options.time);
  const SensorResponse sensor(camera, options, meteredExposure(sample, W, H, options.exposure_ev));
  // Bands of rows, each with a buffer of pixel-centre samples one row larger on both sides, so that the
  // samples of a 24-megapixel image are never all held at once.
  ImageU8 image(W, H, 3);
  constexpr int kBand = 64;
  tbb::enumerable_thread_specific<std::vector<Sample>> buffers;
  tbb::parallel_for(0, (H + kBand - 1) / kBand, [&](int band) {
    const int y0 = band * kBand, y1 = std::min(H, y0 + kBand), top = std::max(0, y0 - 1), bottom = std::min(H, y1 + 1);
    std::vector<Sample>& centres = buffers.local();
    centres.resize(std::size_t(bottom - top) * W);
    const auto at = [&](int x, int y) -> Sample& { return centres[std::size_t(y - top) * W + x]; };
    ShadowHints hints(caster.scene());
    for (int y = top; y < bottom; ++y)
      for (int x = 0; x < W; ++x) at(x, y) = sample(x, y, hints);
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < W; ++x) sensor(x, y, pixelRadiance(sample, x, y, W, H, at, hints), &image.at(x, y, 0));
  });
  return image;
}

}  // namespace raves::sim
