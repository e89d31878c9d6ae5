#pragma once
// A camera's response to the radiance reaching each pixel: exposure, vignetting, shot and read noise (hashed per
// pixel, so independent of the order pixels are finished in), display gamma and 8-bit quantisation.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "raves/core/camera.hpp"
#include "raves/sim/camera_sim.hpp"
#include "raves/sim/random.hpp"

namespace raves::sim {

/// Linear intensity to 8-bit display gamma: lround(255 v^(1/2.2)), without a power per channel. A table over
/// sqrt(v), which is close to the gamma curve, is fine enough that each entry spans at most one step.
class GammaEncoder {
 public:
  GammaEncoder() {
    for (int k = 0; k < 255; ++k) upper_[k] = std::pow((k + 0.5f) / 255.0f, 2.2f);
    for (int i = 0; i < kEntries; ++i) {
      const float v = float(i) / (kEntries - 1) * float(i) / (kEntries - 1);
      table_[i] = std::uint8_t(std::upper_bound(upper_, upper_ + 255, v) - upper_);
    }
  }
  std::uint8_t operator()(float v) const {  // v in [0, 1]
    const std::uint8_t k = table_[int(std::sqrt(v) * (kEntries - 1))];
    return k < 255 && v >= upper_[k] ? k + 1 : k;
  }

 private:
  static constexpr int kEntries = 4096;
  float upper_[255];  ///< the least linear value encoded as k + 1
  std::uint8_t table_[kEntries];
};

/// Radiance to BGR pixel values. Inline: it runs once per pixel.
class SensorResponse {
 public:
  SensorResponse(const CameraModel& camera, const CameraSimOptions& options, float exposure)
      : options_(options), exposure_(exposure), cx_(0.5 * (camera.width() - 1)), cy_(0.5 * (camera.height() - 1)),
        rmax2_(cx_ * cx_ + cy_ * cy_), vignette_(camera.name() == "fisheye" ? 0.45f : 0.3f), width_(camera.width()) {}

  void operator()(int x, int y, const Eigen::Vector3f& radiance, std::uint8_t* bgr) const {
    float gain = exposure_;
    if (options_.vignetting) gain *= float(1.0 - vignette_ * ((x - cx_) * (x - cx_) + (y - cy_) * (y - cy_)) / rmax2_);
    const std::uint64_t h = hash64(options_.seed, std::uint64_t(y) * width_ + x);
    for (int k = 0; k < 3; ++k) {
      float v = radiance[k] * gain;
      if (options_.noise)  // shot noise grows with the signal, read noise is constant
        v += std::sqrt(std::max(v, 0.0f) * 0.0015f + 0.0025f * 0.0025f) * toNearGaussian(mix64(h + std::uint64_t(k)));
      bgr[2 - k] = encode_(std::clamp(v, 0.0f, 1.0f));
    }
  }

 private:
  const CameraSimOptions& options_;
  float exposure_;
  double cx_, cy_, rmax2_;
  float vignette_;
  int width_;
  GammaEncoder encode_;
};

}  // namespace raves::sim
