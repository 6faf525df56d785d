// rng.h: the project's one random generator (SplitMix64, Steele, Lea and Flood 2014). Its output is
// defined bit for bit on every platform: no std::*_distribution, no std::random_device, no global
// state. The terrain generator, the start jitter, the boundary bootstrap and the chaos test's
// surrogates all draw from it.
#pragma once

#include <cstdint>

namespace hop {

/// SplitMix64 finaliser: a good 64-bit mix.
inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// SplitMix64 generator with tiny, portable conversions.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    return mix64(state_);
  }
  /// uniform in [0, 1) with 53 random bits
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// uniform in [lo, hi]
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// integer uniform in [lo, hi]
  int uniform_int(int lo, int hi) {
    std::uint64_t n = static_cast<std::uint64_t>(hi - lo) + 1u;
    return lo + static_cast<int>(next() % n);
  }
  bool chance(double p) { return uniform() < p; }
  /// approximately standard normal (Irwin-Hall sum of 12 uniforms minus 6): no libm calls
  double normal() {
    double s = 0;
    for (int i = 0; i < 12; ++i) s += uniform();
    return s - 6.0;
  }

 private:
  std::uint64_t state_;
};

}  // namespace hop
