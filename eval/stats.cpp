// stats.cpp: Wilson interval, McNemar exact test, Holm adjustment, normal intervals of means.
#include "stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace hop {

Interval wilson_interval(int successes, int n, double z) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (n <= 0 || successes < 0 || successes > n) return {nan, nan};
  const double nn = n, p = successes / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  Interval r{std::max(0.0, centre - half), std::min(1.0, centre + half)};
  if (successes == 0) r.low = 0;
  if (successes == n) r.high = 1;
  return r;
}

double mcnemar_exact_p(int b, int c) {
  if (b < 0 || c < 0) return std::numeric_limits<double>::quiet_NaN();
  const int n = b + c, k = std::min(b, c);
  if (n == 0 || 2 * k == n) return 1.0;
  // P(X <= k) = sum_i C(n, i) / 2^n, summed in log space (terms rise with i for i <= k < n/2)
  const double ln2n = n * std::log(2.0);
  auto log_term = [&](int i) {
    return std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - ln2n;
  };
  const double top = log_term(k);
  double s = 0;
  for (int i = 0; i <= k; ++i) s += std::exp(log_term(i) - top);
  return std::min(1.0, 2.0 * std::exp(top) * s);
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  std::vector<double> out(p.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isnan(p[i])) idx.push_back(i);
  // ascending p, ties by input position (stable: same output for the same input)
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  const double m = static_cast<double>(idx.size());
  double running = 0;
  for (std::size_t j = 0; j < idx.size(); ++j) {
    running = std::max(running, std::min(1.0, (m - static_cast<double>(j)) * p[idx[j]]));
    out[idx[j]] = running;
  }
  return out;
}

namespace {

// mean and sample variance (n − 1) of xs; the variance is NaN with fewer than two values
std::pair<double, double> mean_variance(const std::vector<double>& xs) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (xs.empty()) return {nan, nan};
  const double n = static_cast<double>(xs.size());
  const double m = std::accumulate(xs.begin(), xs.end(), 0.0) / n;
  if (xs.size() < 2) return {m, nan};
  double ss = 0;
  for (double x : xs) ss += (x - m) * (x - m);
  return {m, ss / (n - 1)};
}

}  // namespace

MeanInterval mean_interval(const std::vector<double>& xs, double z) {
  const auto [m, v] = mean_variance(xs);
  const double h = z * std::sqrt(v) / std::sqrt(static_cast<double>(xs.size()));
  return {static_cast<int>(xs.size()), m, m - h, m + h};
}

MeanInterval welch_difference(const std::vector<double>& xs, const std::vector<double>& ys, double z) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const int n = static_cast<int>(xs.size() + ys.size());
  if (xs.size() < 2 || ys.size() < 2) return {n, nan, nan, nan};
  const auto [mx, vx] = mean_variance(xs);
  const auto [my, vy] = mean_variance(ys);
  const double h = z * std::sqrt(vx / static_cast<double>(xs.size()) + vy / static_cast<double>(ys.size()));
  return {n, mx - my, mx - my - h, mx - my + h};
}

}  // namespace hop
