#include "raves/sim/texture.hpp"

#include <algorithm>
#include <cmath>

#include "raves/sim/random.hpp"

namespace raves::sim {
namespace {

// One finaliser per lattice point (four per noise sample), whose input differs for any two nearby points;
// 24 bits of it as a float in [0, 1).
float lattice(std::uint64_t seed, std::int64_t x, std::int64_t y) {
  const std::uint64_t h = mix64(seed + std::uint64_t(x) * 0x9E3779B97F4A7C15ull + std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full);
  return float(h >> 40) * 0x1p-24f;
}

float valueNoise(std::uint64_t seed, float x, float y) {
  const float fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int64_t(fx), iy = std::int64_t(fy);
  float tx = x - fx, ty = y - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  const float a = lattice(seed, ix, iy), b = lattice(seed, ix + 1, iy);
  const float c = lattice(seed, ix, iy + 1), d = lattice(seed, ix + 1, iy + 1);
  return (a + (b - a) * tx) * (1 - ty) + (c + (d - c) * tx) * ty;
}

std::uint64_t cellHash(std::uint64_t seed, float x, float y) {
  return hash64(seed, std::uint64_t(std::int64_t(std::floor(x))), std::uint64_t(std::int64_t(std::floor(y))));
}

float frac(float x) { return x - std::floor(x); }

// Glyph-like blocks: lines of "characters" on a 5 x 7 grid, grouped into words, with ragged line ends.
float textPattern(const Material& m, float u, float v) {
  const float line_height = m.scale * 1.6f;
  const float line = std::floor(-v / line_height);
  const float in_line = frac(-v / line_height) * 1.6f;  // 0..1.6 in glyph heights
  if (in_line > 1.0f) return 0.0f;                      // leading between lines
  const float char_width = m.scale * 0.7f;
  const float column = std::floor(u / char_width);
  const std::uint64_t line_seed = hash64(m.seed, std::uint64_t(std::int64_t(line)));
  // Words of 2..8 characters separated by one blank; the line ends after a random length.
  const float line_length = 12.0f + float(toUnit(line_seed) * 40.0);
  if (column < 0 || column > line_length) return 0.0f;
  const std::uint64_t word_hash = hash64(line_seed, std::uint64_t(std::int64_t(column) / 6));
  if (std::int64_t(column) % 6 >= 2 + std::int64_t(word_hash % 4)) return 0.0f;
  const int gx = int(frac(u / char_width) * 6.0f), gy = int(in_line * 7.0f);
  if (gx >= 5) return 0.0f;  // spacing between glyphs
  const std::uint64_t glyph = hash64(line_seed, std::uint64_t(std::int64_t(column)), 77);
  return ((glyph >> (gy * 5 + gx)) & 1u) && toUnit(hash64(glyph, gx, gy)) < m.param + 0.3 ? 1.0f : 0.0f;
}

}  // namespace

float fractalNoise(std::uint64_t seed, float x, float y) {
  return 0.57f * valueNoise(seed, x, y) + 0.29f * valueNoise(seed + 1, 2.03f * x, 2.03f * y) +
         0.14f * valueNoise(seed + 2, 4.1f * x, 4.1f * y);
}

float patternValue(const Material& m, float u, float v) {
  switch (m.pattern) {
    case Pattern::Solid:
      return 0.0f;
    case Pattern::Noise:
      return fractalNoise(m.seed, u / m.scale, v / m.scale);
    case Pattern::Stripes:
      return frac(u / m.scale) < m.param ? 1.0f : 0.0f;
    case Pattern::Tiles: {
      const float fu = frac(u / m.scale), fv = frac(v / m.scale);
      if (fu < m.param || fv < m.param) return 1.0f;
      return 0.35f * float(toUnit(cellHash(m.seed, u / m.scale, v / m.scale)));
    }
    case Pattern::Bricks: {
      const float row = std::floor(v / m.scale);
      const float x = u / (2.2f * m.scale) + (std::int64_t(row) % 2 ? 0.5f : 0.0f);
      if (frac(v / m.scale) < 0.12f || frac(x) < 0.06f) return 1.0f;
      return 0.4f * float(toUnit(cellHash(m.seed, x, row)));
    }
    case Pattern::Text:
      return textPattern(m, u, v);
    case Pattern::Windows: {
      const float cu = frac(u / (m.scale * 0.9f)), cv = frac(v / m.scale);
      const bool glass = cu > 0.25f && cu < 0.75f && cv > 0.3f && cv < 0.8f;
      const bool frame = cu > 0.22f && cu < 0.78f && cv > 0.27f && cv < 0.83f;
      return glass ? 1.0f : frame ? 0.5f : 0.0f;
    }
    case Pattern::Checker: {
      const float x = u / m.scale + 0.5f * m.cells_x, y = v / m.scale + 0.5f * m.cells_y;
      if (x < 0 || y < 0 || x >= m.cells_x || y >= m.cells_y) return 0.0f;
      return (int(x) + int(y)) % 2 == 0 ? 1.0f : 0.0f;
    }
    case Pattern::Wood: {
      const float warp = fractalNoise(m.seed, u / (4 * m.scale), v / (0.5f * m.scale));
      return 0.5f + 0.5f * std::sin(6.2831853f * (v / m.scale + 3.0f * warp));
    }
    case Pattern::Foliage: {
      const float n = fractalNoise(m.seed, u / m.scale, v / m.scale);
      return std::clamp((n - m.param) * 8.0f + 0.5f, 0.0f, 1.0f);
    }
  }
  return 0.0f;
}

SurfaceSample sampleMaterial(const Material& m, float u, float v) {
  const float value = patternValue(m, u, v);
  SurfaceSample s;
  s.albedo = m.colour_a + (m.colour_b - m.colour_a) * value;
  if (m.grain > 0) {
    // Grain a few millimetres to centimetres across: the fine texture real surfaces have at close range.
    const float g = valueNoise(m.seed + 17, u * 40.0f, v * 40.0f) - 0.5f;
    s.albedo *= 1.0f + m.grain * 2.0f * g;
  }
  s.albedo = s.albedo.cwiseMax(0.0f).cwiseMin(1.0f);
  s.reflectivity = std::clamp(m.reflectivity + m.reflectivity_gain * (value - 0.5f), 0.01f, m.retro ? 4.0f : 1.0f);
  return s;
}

}  // namespace raves::sim
