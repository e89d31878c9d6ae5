#pragma once
// Deterministic randomness for the simulator. Everything random is either drawn from a seeded Rng in a fixed
// order (scene layout) or hashed from (seed, index) (per pixel, per point), so results do not depend on how
// the parallel loops are scheduled, nor on the standard library's distribution implementations.
#include <cmath>
#include <cstdint>

namespace raves::sim {

/// splitmix64 finaliser: a well-mixed 64-bit hash.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
inline std::uint64_t hash64(std::uint64_t a, std::uint64_t b) { return mix64(a ^ mix64(b)); }
inline std::uint64_t hash64(std::uint64_t a, std::uint64_t b, std::uint64_t c) { return hash64(hash64(a, b), c); }

/// Uniform in [0, 1) from 53 bits of a hash.
inline double toUnit(std::uint64_t h) { return double(h >> 11) * 0x1.0p-53; }

/// Standard normal from two hashes (Box-Muller).
inline double toGaussian(std::uint64_t h) {
  const double u1 = 1.0 - toUnit(h), u2 = toUnit(mix64(h));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// Nearly standard normal from one hash, cheaply: the sum of its four 16-bit parts as uniforms (Irwin-Hall),
/// scaled to unit variance. Bounded by +-3.46: for pixel noise, where millions are drawn and tails do not matter.
inline float toNearGaussian(std::uint64_t h) {
  const std::uint64_t sum = (h & 0xffff) + ((h >> 16) & 0xffff) + ((h >> 32) & 0xffff) + (h >> 48);
  return ((float(sum) + 2.0f) * (1.0f / 65536.0f) - 2.0f) * 1.7320508f;  // parts centred on (k + 1/2) / 2^16
}

/// A sequential generator for layout decisions.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(mix64(seed)) {}
  std::uint64_t next() { return state_ = mix64(state_); }
  double uniform() { return toUnit(next()); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi_inclusive) { return lo + int(next() % std::uint64_t(hi_inclusive - lo + 1)); }
  bool chance(double p) { return uniform() < p; }
  double gaussian() { return toGaussian(next()); }
  /// An independent generator for a sub-task, so adding draws in one place does not shift another.
  Rng fork(std::uint64_t salt) { return Rng(hash64(next(), salt)); }

 private:
  std::uint64_t state_;
};

}  // namespace raves::sim
