#pragma once
// Procedural surface materials. A material's pattern gives a value m in [0, 1] at each surface point (u, v in
// metres); the camera sees albedo lerp(colour_a, colour_b, m) with fine grain, the LiDAR sees a 905 nm
// reflectivity that the same pattern modulates by `reflectivity_gain`, so the two are correlated but not equal:
// gain 0 makes a pattern invisible to the LiDAR (ink on paper), a negative gain inverts its contrast, and
// retro-reflective material (road signs, number plates) returns far more than any diffuse surface.
#include <Eigen/Core>
#include <cstdint>

namespace raves::sim {

enum class Pattern : std::uint8_t {
  Solid,
  Noise,     ///< fractal value noise (asphalt, plaster, rock); `scale` is the coarsest feature size
  Stripes,   ///< stripes along u of period `scale`, duty `param`
  Tiles,     ///< square tiles of size `scale` with grout lines of width `param` * scale, per-tile shade
  Bricks,    ///< running-bond bricks of height `scale`
  Text,      ///< lines of glyph-like blocks of height `scale` (posters, signs, book spines)
  Windows,   ///< a facade: one window per cell of height `scale`, glass has m = 1
  Checker,   ///< a calibration board: `cells_x` x `cells_y` squares of side `scale` centred on (0, 0), white outside
  Wood,      ///< noise-warped stripes
  Foliage,   ///< thresholded noise: leaves and dark gaps
};

struct Material {
  Pattern pattern = Pattern::Solid;
  Eigen::Vector3f colour_a{0.5f, 0.5f, 0.5f};  ///< linear RGB albedo at m = 0
  Eigen::Vector3f colour_b{0.1f, 0.1f, 0.1f};  ///< linear RGB albedo at m = 1
  float scale = 1.0f;
  float param = 0.5f;
  float grain = 0.08f;  ///< relative amplitude of fine albedo noise
  int cells_x = 8, cells_y = 6;
  std::uint64_t seed = 0;

  float reflectivity = 0.3f;       ///< mean 905 nm reflectivity, 0..1 for diffuse surfaces
  float reflectivity_gain = 0.0f;  ///< reflectivity change from m = 0 to m = 1
  bool retro = false;              ///< retro-reflective: bright and nearly independent of incidence
};

struct SurfaceSample {
  Eigen::Vector3f albedo;
  float reflectivity;
};

/// The pattern value alone (0..1), exact at pattern edges so that board corners are where the geometry says.
float patternValue(const Material& material, float u, float v);
SurfaceSample sampleMaterial(const Material& material, float u, float v);

/// Fractal value noise in [0, 1) (three octaves), used for textures and for the sky.
float fractalNoise(std::uint64_t seed, float x, float y);

}  // namespace raves::sim
