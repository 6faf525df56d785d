// chaos.cpp: CV, return map, period, sample entropy, Rosenstein exponent, AR fit, surrogates.
#include "chaos.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>

namespace hop {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// smallest LDLT pivot magnitude of an AR fit's normal equations that still counts as regular
constexpr double kSingularPivot = 1e-300;

double mean_of(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

// sample (n - 1) or population (n) standard deviation
double sd_of(const std::vector<double>& x, bool sample) {
  if (x.size() < 2) return kNaN;
  double m = mean_of(x), s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(sample ? x.size() - 1 : x.size()));
}

// uniform integer in [0, n) from a 64-bit generator, without modulo bias
std::uint64_t uniform_below(std::mt19937_64& g, std::uint64_t n) {
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                              std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t v;
  do v = g(); while (v >= limit);
  return v % n;
}

}  // namespace

void shuffle_series(std::vector<double>& x, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  for (std::size_t i = x.size(); i > 1; --i) std::swap(x[i - 1], x[uniform_below(g, i)]);
}

std::vector<double> ar_coefficients(const std::vector<double>& y, int order) {
  if (order < 1 || y.size() <= static_cast<std::size_t>(order)) return {};
  const Eigen::Index n = static_cast<Eigen::Index>(y.size()), q = order;
  auto at = [&](Eigen::Index i) { return y[static_cast<std::size_t>(i)]; };
  // normal equations of y[t] = sum_k a[k] y[t - 1 - k] over t = q .. n - 1, summed term by term
  // in t order (not as a product X^T X, whose rounding would depend on Eigen's blocking)
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(q, q);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(q);
  for (Eigen::Index t = q; t < n; ++t)
    for (Eigen::Index j = 0; j < q; ++j) {
      rhs(j) += at(t) * at(t - 1 - j);
      for (Eigen::Index k = 0; k < q; ++k) gram(j, k) += at(t - 1 - j) * at(t - 1 - k);
    }
  // the Gram matrix is symmetric positive semi-definite: pivoted LDLT; a vanishing (or
  // non-finite) pivot means there is no unique fit
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(gram);
  if (ldlt.info() != Eigen::Success) return {};
  for (Eigen::Index i = 0; i < q; ++i)
    if (!(std::fabs(ldlt.vectorD()(i)) > kSingularPivot)) return {};
  const Eigen::VectorXd a = ldlt.solve(rhs);
  return std::vector<double>(a.data(), a.data() + q);
}

std::vector<double> linear_surrogate(const std::vector<double>& x, int order, std::uint64_t seed) {
  const std::size_t n = x.size(), q = static_cast<std::size_t>(std::max(order, 1));
  if (n <= 2 * q + 2) return x;
  const double m = mean_of(x);
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = x[i] - m;
  // least-squares AR(q) fit about the mean
  const std::vector<double> a = ar_coefficients(y, static_cast<int>(q));
  if (a.empty()) return x;
  // residuals, shuffled, drive the model from the series' own first values
  std::vector<double> e;
  for (std::size_t t = q; t < n; ++t) {
    double pred = 0;
    for (std::size_t k = 0; k < q; ++k) pred += a[k] * y[t - 1 - k];
    e.push_back(y[t] - pred);
  }
  shuffle_series(e, seed);
  std::vector<double> s(y.begin(), y.begin() + static_cast<long>(q));
  for (std::size_t t = q; t < n; ++t) {
    double v = e[t - q];
    for (std::size_t k = 0; k < q; ++k) v += a[k] * s[t - 1 - k];
    s.push_back(v);
  }
  for (double v : s)
    if (!std::isfinite(v)) return x;  // an explosive fit: no surrogate
  // rank-remap onto the original values (ties by position: deterministic)
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t i, std::size_t j) { return s[i] < s[j]; });
  std::vector<double> sorted = x, out(n);
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t r = 0; r < n; ++r) out[idx[r]] = sorted[r];
  return out;
}

double return_map_slope(const std::vector<double>& x) {
  if (x.size() < 3) return kNaN;
  double m = mean_of(x), sxy = 0, sxx = 0;
  for (std::size_t n = 0; n + 1 < x.size(); ++n) {
    sxy += (x[n + 1] - m) * (x[n] - m);
    sxx += (x[n] - m) * (x[n] - m);
  }
  return sxx > 0 ? sxy / sxx : kNaN;
}

int smallest_period(const std::vector<double>& x, int kmax, double tol) {
  const std::size_t n = x.size();
  if (kmax < 1 || n < 2 * static_cast<std::size_t>(kmax) || n < 2) return -1;
  double sd = sd_of(x, false);
  if (!(sd > 0)) return 1;  // constant series
  for (int k = 1; k <= kmax; ++k) {
    double s = 0;
    for (std::size_t i = 0; i + k < n; ++i) s += (x[i + k] - x[i]) * (x[i + k] - x[i]);
    double rms = std::sqrt(s / static_cast<double>(n - k));
    if (rms / sd < tol) return k;
  }
  return 0;
}

double sample_entropy(const std::vector<double>& x, int m, double r) {
  if (m < 1 || !(r >= 0) || x.size() <= static_cast<std::size_t>(m) + 1) return kNaN;
  const std::size_t templates = x.size() - static_cast<std::size_t>(m);
  // count pairs (i < j) matching over m points, and of those, over m + 1 points
  long long b = 0, a = 0;
  for (std::size_t i = 0; i + 1 < templates; ++i) {
    for (std::size_t j = i + 1; j < templates; ++j) {
      bool match = true;
      for (int k = 0; k < m && match; ++k) match = std::fabs(x[i + k] - x[j + k]) <= r;
      if (!match) continue;
      ++b;
      if (std::fabs(x[i + m] - x[j + m]) <= r) ++a;
    }
  }
  if (a == 0 || b == 0) return kNaN;
  return -std::log(static_cast<double>(a) / static_cast<double>(b));
}

double lyapunov_rosenstein(const std::vector<double>& x, const LyapunovOptions& o) {
  if (o.dim < 1 || o.delay < 1 || o.fit_end <= o.fit_start || o.fit_start < 0) return kNaN;
  const long span = static_cast<long>(o.dim - 1) * o.delay;
  const long points = static_cast<long>(x.size()) - span;  // embedded vectors
  const long usable = points - o.fit_end;                  // vectors that can be followed fit_end steps
  if (usable < 10) return kNaN;
  auto dist2 = [&](long i, long j) {
    double s = 0;
    for (int d = 0; d < o.dim; ++d) {
      double e = x[static_cast<std::size_t>(i + d * o.delay)] - x[static_cast<std::size_t>(j + d * o.delay)];
      s += e * e;
    }
    return s;
  };
  // mean log divergence after k steps over the nearest-neighbour pairs
  const int steps = o.fit_end + 1;
  std::vector<double> sum_log(static_cast<std::size_t>(steps), 0.0);
  std::vector<long> count(static_cast<std::size_t>(steps), 0);
  for (long i = 0; i < usable; ++i) {
    long best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (long j = 0; j < usable; ++j) {
      if (std::labs(i - j) <= o.theiler) continue;
      double d = dist2(i, j);
      if (d > 0 && d < best_d) best_d = d, best = j;
    }
    if (best < 0) continue;
    for (int k = 0; k < steps; ++k) {
      double d = dist2(i + k, best + k);
      if (d > 0) {
        sum_log[static_cast<std::size_t>(k)] += 0.5 * std::log(d);
        ++count[static_cast<std::size_t>(k)];
      }
    }
  }
  // slope of the mean log divergence over the fit range
  double sk = 0, sy = 0, skk = 0, sky = 0;
  int n = 0;
  for (int k = o.fit_start; k <= o.fit_end; ++k) {
    long c = count[static_cast<std::size_t>(k)];
    if (c < 10) return kNaN;
    double y = sum_log[static_cast<std::size_t>(k)] / static_cast<double>(c);
    sk += k, sy += y, skk += double(k) * k, sky += k * y, ++n;
  }
  double den = n * skk - sk * sk;
  return den > 0 ? (n * sky - sk * sy) / den : kNaN;
}

namespace {

// mean and sample SD of the values into mean and sd; left as they are for fewer than two
void set_mean_sd(const std::vector<double>& v, double& mean, double& sd) {
  if (v.size() < 2) return;
  mean = mean_of(v);
  sd = sd_of(v, true);
}

// exponents of `surrogates` shuffled and (when on) linear surrogates of the series into c
void compare_surrogates(const std::vector<double>& lengths, const EvalParams& p, const LyapunovOptions& o,
                        std::uint64_t seed, ChaosMetrics& c) {
  std::vector<double> s, ex, lin;
  std::mt19937_64 seeds(seed);
  for (int k = 0; k < p.surrogates; ++k) {
    // shuffled: same values, no order
    s = lengths;
    shuffle_series(s, seeds());
    double l = lyapunov_rosenstein(s, o);
    if (std::isfinite(l)) ex.push_back(l);
    // linear: same values and autocorrelation, no nonlinear structure
    std::uint64_t lin_seed = seeds();
    if (p.linear_surrogate_order > 0) {
      double ll = lyapunov_rosenstein(linear_surrogate(lengths, p.linear_surrogate_order, lin_seed), o);
      if (std::isfinite(ll)) lin.push_back(ll);
    }
  }
  set_mean_sd(ex, c.surrogate_mean, c.surrogate_sd);
  set_mean_sd(lin, c.linear_mean, c.linear_sd);
}

// chaotic: aperiodic and an exponent positive and above both kinds of surrogates; -1 undefined
int chaotic_verdict(const ChaosMetrics& c, const EvalParams& p) {
  const bool linear_on = p.linear_surrogate_order > 0;
  if (c.period > 0) return 0;
  if (!(c.period == 0 && std::isfinite(c.lyapunov) && std::isfinite(c.surrogate_mean) &&
        (!linear_on || std::isfinite(c.linear_mean))))
    return -1;
  bool above = c.lyapunov > 0 && c.lyapunov > c.surrogate_mean + p.surrogate_sigma * c.surrogate_sd;
  if (linear_on) above = above && c.lyapunov > c.linear_mean + p.surrogate_sigma * c.linear_sd;
  return above ? 1 : 0;
}

}  // namespace

ChaosMetrics stride_chaos(const std::vector<double>& lengths, const EvalParams& p, std::uint64_t seed) {
  ChaosMetrics c;
  c.mean = c.cv = c.return_slope = c.sampen = c.lyapunov = c.surrogate_mean = c.surrogate_sd = kNaN;
  c.linear_mean = c.linear_sd = kNaN;
  c.period = -1;
  c.chaotic = -1;
  const std::size_t n = lengths.size();
  if (n == 0) return c;
  for (double v : lengths)
    if (!std::isfinite(v)) return c;  // a broken series gives no numbers at all
  c.mean = mean_of(lengths);
  if (n < static_cast<std::size_t>(std::max(p.stride_min_n, 3))) return c;

  // dispersion, return map, period
  double sd = sd_of(lengths, true);
  c.cv = std::fabs(c.mean) > 0 ? sd / std::fabs(c.mean) : kNaN;
  c.return_slope = return_map_slope(lengths);
  c.period = smallest_period(lengths, p.period_max, p.period_tol);

  // sample entropy
  if (n >= static_cast<std::size_t>(p.sampen_min_n)) c.sampen = sample_entropy(lengths, p.sampen_m, p.sampen_r * sd);

  // Lyapunov exponent against shuffled and linear surrogates
  if (n >= static_cast<std::size_t>(p.lyapunov_min_n)) {
    LyapunovOptions o{p.lyapunov_dim, p.lyapunov_delay, p.lyapunov_theiler, p.lyapunov_fit_start,
                      p.lyapunov_fit_end};
    c.lyapunov = lyapunov_rosenstein(lengths, o);
    if (std::isfinite(c.lyapunov) && p.surrogates >= 2) compare_surrogates(lengths, p, o, seed, c);
  }
  c.chaotic = chaotic_verdict(c, p);
  return c;
}

}  // namespace hop
