// chaos_series.h: seeded test series for the chaos test — linear nulls, chaotic maps, noisy periodic
// patterns — shared by tests/eval/chaos_test.cpp and the null benchmark (tests/bench/chaos_null.cpp).
//
// Random numbers come from SplitMix64 (util/rng.h) and standard_normal (eval/chaos.h), so every
// series is the same on every platform.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "eval/chaos.h"
#include "util/rng.h"

namespace hop::chaos_series {

/// Burn-in dropped from the start of every series.
constexpr int kBurnIn = 500;

/// Gaussian AR(2) y[t] = a1 y[t-1] + a2 y[t-2] + e, e ~ N(0, 1) (AR(1) with a2 = 0, white with both 0).
inline std::vector<double> ar2(double a1, double a2, std::size_t n, std::uint64_t seed) {
  SplitMix64 g(seed);
  std::vector<double> y;
  double y1 = 0, y2 = 0;
  for (std::size_t i = 0; i < n + kBurnIn; ++i) {
    const double v = a1 * y1 + a2 * y2 + standard_normal(g);
    y2 = y1;
    y1 = v;
    if (i >= kBurnIn) y.push_back(v);
  }
  return y;
}

/// exp of a Gaussian AR(1) with coefficient phi and innovation SD 0.5: a static nonlinear transform
/// of a linear process (skewed values, linear dynamics).
inline std::vector<double> exp_ar1(double phi, std::size_t n, std::uint64_t seed) {
  std::vector<double> y = ar2(phi, 0, n, seed);
  for (double& v : y) v = std::exp(0.5 * v);
  return y;
}

/// Logistic map x -> r x (1 - x), from a seeded start in (0.1, 0.9).
inline std::vector<double> logistic(double r, std::size_t n, std::uint64_t seed) {
  SplitMix64 g(seed);
  double x = g.uniform(0.1, 0.9);
  std::vector<double> out;
  for (std::size_t i = 0; i < n + kBurnIn; ++i) {
    x = r * x * (1 - x);
    if (i >= kBurnIn) out.push_back(x);
  }
  return out;
}

/// x of the Henon map (a = 1.4, b = 0.3), from a seeded start near the origin.
inline std::vector<double> henon(std::size_t n, std::uint64_t seed) {
  SplitMix64 g(seed);
  double a = g.uniform(-0.1, 0.1), b = g.uniform(-0.1, 0.1);
  std::vector<double> out;
  for (std::size_t i = 0; i < n + kBurnIn; ++i) {
    const double an = 1 - 1.4 * a * a + b;
    b = 0.3 * a;
    a = an;
    if (i >= kBurnIn) out.push_back(a);
  }
  return out;
}

/// A noisy stride-like map: stride lengths l = 0.45 + 0.1 u in metres, u following the logistic map
/// r = 3.8 with dynamic noise N(0, 0.005) (kept inside (0.001, 0.999)), observed with noise of 10 %
/// of the signal's SD (0.1 * 0.1 * 0.27 m).
inline std::vector<double> stride_map(std::size_t n, std::uint64_t seed) {
  SplitMix64 g(seed);
  double u = g.uniform(0.1, 0.9);
  std::vector<double> out;
  for (std::size_t i = 0; i < n + kBurnIn; ++i) {
    u = 3.8 * u * (1 - u) + 0.005 * standard_normal(g);
    u = std::fmin(0.999, std::fmax(0.001, u));
    if (i >= kBurnIn) out.push_back(0.45 + 0.1 * u + 0.1 * 0.1 * 0.27 * standard_normal(g));
  }
  return out;
}

/// A periodic pattern of `period` values drawn uniformly in [0.4, 0.6], repeated over n strides, with
/// Gaussian noise of `noise` times the pattern's SD added to every stride.
inline std::vector<double> noisy_period(int period, double noise, std::size_t n, std::uint64_t seed) {
  SplitMix64 g(seed);
  std::vector<double> pattern;
  double m = 0, ss = 0;
  for (int k = 0; k < period; ++k) pattern.push_back(g.uniform(0.4, 0.6));
  for (double v : pattern) m += v / period;
  for (double v : pattern) ss += (v - m) * (v - m);
  const double sd = std::sqrt(ss / period);
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(pattern[i % static_cast<std::size_t>(period)] + noise * sd * standard_normal(g));
  return out;
}

/// A named seeded series generator.
struct Generator {
  std::string name;
  std::vector<double> (*make)(std::size_t n, std::uint64_t seed);
};

/// The linear nulls of the false-alarm checks: white, AR(1) phi 0.3, 0.9, -0.8, AR(2) (0.6, -0.3),
/// exp-AR(1) phi 0.7.
inline const std::vector<Generator>& linear_nulls() {
  static const std::vector<Generator> g = {
      {"white", [](std::size_t n, std::uint64_t s) { return ar2(0, 0, n, s); }},
      {"AR(1) 0.3", [](std::size_t n, std::uint64_t s) { return ar2(0.3, 0, n, s); }},
      {"AR(1) 0.9", [](std::size_t n, std::uint64_t s) { return ar2(0.9, 0, n, s); }},
      {"AR(1) -0.8", [](std::size_t n, std::uint64_t s) { return ar2(-0.8, 0, n, s); }},
      {"AR(2) 0.6 -0.3", [](std::size_t n, std::uint64_t s) { return ar2(0.6, -0.3, n, s); }},
      {"exp-AR(1) 0.7", [](std::size_t n, std::uint64_t s) { return exp_ar1(0.7, n, s); }},
  };
  return g;
}

/// The chaotic series of the power checks: logistic r = 4, Henon, the noisy stride-like map.
inline const std::vector<Generator>& chaotic_maps() {
  static const std::vector<Generator> g = {
      {"logistic r=4", [](std::size_t n, std::uint64_t s) { return logistic(4.0, n, s); }},
      {"Henon", [](std::size_t n, std::uint64_t s) { return henon(n, s); }},
      {"stride map", [](std::size_t n, std::uint64_t s) { return stride_map(n, s); }},
  };
  return g;
}

/// Series of `make` (seeds 1 .. m) flagged chaotic by stride_chaos with parameters p.
inline int flagged(const Generator& make, std::size_t n, int m, const EvalParams& p) {
  int f = 0;
  for (int s = 1; s <= m; ++s) {
    const std::uint64_t seed = static_cast<std::uint64_t>(s);
    f += stride_chaos(make.make(n, seed), p, mix64(seed + 0x9e37u)).chaotic == 1;
  }
  return f;
}

/// The generator's self-consistency: of m surrogates of the Gaussian-copula null fitted to `x`
/// (seeds 1 .. m), how many the chaos test flags chaotic.
inline int self_flagged(const std::vector<double>& x, int m, const EvalParams& p) {
  const CopulaNull null(x, p.linear_surrogate_order);
  int f = 0;
  for (int s = 1; s <= m; ++s) {
    SplitMix64 g(mix64(static_cast<std::uint64_t>(s)));
    f += stride_chaos(null.draw(g), p, mix64(static_cast<std::uint64_t>(s) + 0x51u)).chaotic == 1;
  }
  return f;
}

}  // namespace hop::chaos_series
