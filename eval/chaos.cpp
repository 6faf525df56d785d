// chaos.cpp: CV, return map, period, sample entropy, Rosenstein exponent, prediction error, AR fit,
// Gaussian-copula surrogates and the chaos test.
#include "chaos.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <boost/math/distributions/normal.hpp>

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

}  // namespace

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

double standard_normal(SplitMix64& rng) {
  const double u = (static_cast<double>(rng.next() >> 11) + 0.5) * 0x1.0p-53;
  return boost::math::quantile(boost::math::normal_distribution<double>(), u);
}

namespace {

// positions of x in ascending order of value, ties by position (deterministic)
std::vector<std::size_t> rank_order(const std::vector<double>& x) {
  std::vector<std::size_t> idx(x.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t i, std::size_t j) { return x[i] < x[j]; });
  return idx;
}

// whether every root of the AR model lies inside the unit circle (companion matrix eigenvalues)
bool stationary(const std::vector<double>& a) {
  const Eigen::Index q = static_cast<Eigen::Index>(a.size());
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(q, q);
  for (Eigen::Index k = 0; k < q; ++k) c(0, k) = a[static_cast<std::size_t>(k)];
  for (Eigen::Index k = 1; k < q; ++k) c(k, k - 1) = 1;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(c, false);
  if (es.info() != Eigen::Success) return false;
  return es.eigenvalues().cwiseAbs().maxCoeff() < 1;
}

// burn-in of a surrogate's AR run, from zero
constexpr std::size_t kBurnIn = 200;

// The points lo..hi of a delay embedding whose first coordinate is x[i], in ascending order of that
// coordinate, for exact nearest-neighbour searches: scanning outwards from a point, the first
// coordinate's squared difference never falls, and a point's squared distance, summed from that
// square up, is at least it (adding a square never lowers a rounded sum); so once it exceeds the
// distance a neighbour must beat, no point further out can. A difference equal to that distance is
// still visited (a tie may win by its index). When a value of x is not finite (distances may be NaN,
// which has no order) every point is visited, in index order.
class FirstCoordinateOrder {
 public:
  FirstCoordinateOrder(const std::vector<double>& x, long lo, long hi) : x_(x), lo_(lo), hi_(hi) {
    for (double v : x)
      if (!std::isfinite(v)) return;
    std::vector<std::pair<double, long>> p;
    for (long i = lo; i <= hi; ++i) p.emplace_back(x[static_cast<std::size_t>(i)], i);
    std::sort(p.begin(), p.end());
    key_.resize(p.size()), index_.resize(p.size()), pos_.resize(p.size());
    for (std::size_t r = 0; r < p.size(); ++r) {
      key_[r] = p[r].first, index_[r] = p[r].second;
      pos_[static_cast<std::size_t>(p[r].second - lo)] = static_cast<long>(r);
    }
  }

  /// visit(j) for every point j != i outside the Theiler window (|i - j| > theiler) whose first
  /// coordinate lies within bound() of point i's (squared): upwards from i in that coordinate's
  /// order, then downwards; bound() must never grow
  template <class Bound, class Visit>
  void scan(long i, int theiler, const Bound& bound, const Visit& visit) const {
    auto outside = [&](long j) { return j != i && std::labs(i - j) > theiler; };
    if (key_.empty()) {
      for (long j = lo_; j <= hi_; ++j)
        if (outside(j)) visit(j);
      return;
    }
    const double xi = x_[static_cast<std::size_t>(i)];
    auto gap = [&](long r) {
      const double e = xi - key_[static_cast<std::size_t>(r)];
      return e * e;
    };
    // upwards, then downwards: each side ends where its gap is beyond the bound
    const long at = pos_[static_cast<std::size_t>(i - lo_)], end = static_cast<long>(key_.size());
    for (long r = at + 1; r < end && !(gap(r) > bound()); ++r)
      if (outside(index_[static_cast<std::size_t>(r)])) visit(index_[static_cast<std::size_t>(r)]);
    for (long r = at - 1; r >= 0 && !(gap(r) > bound()); --r)
      if (outside(index_[static_cast<std::size_t>(r)])) visit(index_[static_cast<std::size_t>(r)]);
  }

 private:
  const std::vector<double>& x_;
  long lo_, hi_;
  std::vector<double> key_;  ///< first coordinates, ascending
  std::vector<long> index_;  ///< the point of each key
  std::vector<long> pos_;    ///< each point's place in key_ (point i at i - lo)
};

}  // namespace

CopulaNull::CopulaNull(const std::vector<double>& x, int order) {
  const std::size_t n = x.size(), q = static_cast<std::size_t>(std::max(order, 1));
  if (n <= 2 * q + 2) return;
  for (double v : x)
    if (!std::isfinite(v)) return;
  // ranks to Gaussian quantiles
  const std::vector<std::size_t> idx = rank_order(x);
  std::vector<double> z(n);
  const boost::math::normal_distribution<double> normal;
  for (std::size_t r = 0; r < n; ++r)
    z[idx[r]] = boost::math::quantile(normal, (static_cast<double>(r) + 0.5) / static_cast<double>(n));
  std::vector<double> a = ar_coefficients(z, static_cast<int>(q));
  if (a.empty() || !stationary(a)) return;
  a_ = std::move(a);
  sorted_ = x;
  std::sort(sorted_.begin(), sorted_.end());
}

std::vector<double> CopulaNull::draw(SplitMix64& rng) const {
  if (!ok()) return {};
  const std::size_t n = sorted_.size(), q = a_.size();
  // AR(q) with Gaussian innovations, the burn-in dropped
  std::vector<double> s(q, 0.0);
  s.reserve(kBurnIn + n + q);
  for (std::size_t t = q; t < q + kBurnIn + n; ++t) {
    double v = standard_normal(rng);
    for (std::size_t k = 0; k < q; ++k) v += a_[k] * s[t - 1 - k];
    s.push_back(v);
  }
  s.erase(s.begin(), s.begin() + static_cast<long>(q + kBurnIn));
  // its ranks onto the series' own values
  const std::vector<std::size_t> idx = rank_order(s);
  std::vector<double> out(n);
  for (std::size_t r = 0; r < n; ++r) out[idx[r]] = sorted_[r];
  return out;
}

std::vector<double> copula_surrogate(const std::vector<double>& x, int order, std::uint64_t seed) {
  const CopulaNull null(x, order);
  if (!null.ok()) return x;
  SplitMix64 rng(seed);
  return null.draw(rng);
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
  if (n < 8) return -1;
  const std::vector<double> h(x.begin() + static_cast<long>(n / 2), x.end());
  std::size_t kcap = n / 4;
  if (kmax > 0) kcap = std::min(kcap, static_cast<std::size_t>(kmax));
  const double sd = sd_of(h, false);
  if (!(sd > 0)) return 1;  // constant second half
  for (std::size_t k = 1; k <= kcap; ++k) {
    double s = 0;
    for (std::size_t i = 0; i + k < h.size(); ++i) s += (h[i + k] - h[i]) * (h[i + k] - h[i]);
    const double rms = std::sqrt(s / static_cast<double>(h.size() - k));
    if (rms / sd < tol) return static_cast<int>(k);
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
  const FirstCoordinateOrder order(x, 0, usable - 1);
  for (long i = 0; i < usable; ++i) {
    // the nearest point at a nonzero distance, the first in index order among equals
    long best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    order.scan(i, o.theiler, [&] { return best_d; }, [&](long j) {
      const double d = dist2(i, j);
      if (d > 0 && (d < best_d || (d == best_d && j < best))) best_d = d, best = j;
    });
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

double prediction_error(const std::vector<double>& x, const LyapunovOptions& o, int neighbours) {
  if (o.dim < 1 || o.delay < 1 || neighbours < 1 || o.theiler < 0) return kNaN;
  const long n = static_cast<long>(x.size()), span = static_cast<long>(o.dim - 1) * o.delay;
  // points i = span .. n - 2: the vector (x[i], x[i - delay], ...) and its next value x[i + 1]
  const long first = span, last = n - 2;
  if (last - first + 1 < neighbours + 2 * o.theiler + 2) return kNaN;
  const double sd = sd_of(x, false);
  if (!(sd > 0)) return kNaN;
  auto dist2 = [&](long i, long j) {
    double s = 0;
    for (int d = 0; d < o.dim; ++d) {
      const double e = x[static_cast<std::size_t>(i - d * o.delay)] - x[static_cast<std::size_t>(j - d * o.delay)];
      s += e * e;
    }
    return s;
  };
  const std::size_t k = static_cast<std::size_t>(neighbours);
  std::vector<std::pair<double, long>> best;  // the k nearest so far, ascending by (distance, index)
  double sum2 = 0;
  long count = 0;
  const FirstCoordinateOrder order(x, first, last);
  const double inf = std::numeric_limits<double>::infinity();
  for (long i = first; i <= last; ++i) {
    best.clear();
    order.scan(i, o.theiler, [&] { return best.size() == k ? best.back().first : inf; }, [&](long j) {
      const std::pair<double, long> c{dist2(i, j), j};
      if (best.size() == k && !(c < best.back())) return;
      // in place of the last (or after it while fewer than k), then down to its place
      if (best.size() == k) best.back() = c; else best.push_back(c);
      for (std::size_t m = best.size() - 1; m > 0 && c < best[m - 1]; --m) std::swap(best[m], best[m - 1]);
    });
    double pred = 0;
    for (const auto& b : best) pred += x[static_cast<std::size_t>(b.second + 1)];
    const double e = x[static_cast<std::size_t>(i + 1)] - pred / static_cast<double>(best.size());
    sum2 += e * e;
    ++count;
  }
  return std::sqrt(sum2 / static_cast<double>(count)) / sd;
}

double chaos_test_p(int surrogates, int lyapunov_rank, int prediction_rank) {
  if (surrogates < 1 || lyapunov_rank < 0 || prediction_rank < 0) return kNaN;
  const double s1 = static_cast<double>(surrogates) + 1;
  return std::max(1 + lyapunov_rank, 1 + prediction_rank) / s1;
}

namespace {

// the rank test of the exponent and of the prediction error against the Gaussian-copula surrogates
// into c; a surrogate whose statistic is undefined counts against the series
void rank_against_surrogates(const std::vector<double>& lengths, const EvalParams& p, const LyapunovOptions& o,
                             std::uint64_t seed, ChaosMetrics& c) {
  const CopulaNull null(lengths, p.linear_surrogate_order);
  if (!null.ok() || p.surrogates < 1) return;
  SplitMix64 rng(seed);
  c.surrogates = p.surrogates;
  c.lyapunov_rank = c.prediction_rank = 0;
  for (int k = 0; k < p.surrogates; ++k) {
    const std::vector<double> s = null.draw(rng);
    c.lyapunov_rank += !(lyapunov_rosenstein(s, o) < c.lyapunov);
    c.prediction_rank += !(prediction_error(s, o, p.prediction_neighbours) > c.prediction_error);
  }
  c.p_value = chaos_test_p(c.surrogates, c.lyapunov_rank, c.prediction_rank);
}

// chaotic: no period, a positive exponent and the test's p-value at most eval.chaos_alpha; -1 undefined
int chaotic_verdict(const ChaosMetrics& c, const EvalParams& p) {
  if (c.period > 0) return 0;
  if (c.period < 0 || !std::isfinite(c.lyapunov) || std::isnan(c.p_value)) return -1;
  return c.lyapunov > 0 && c.p_value <= p.chaos_alpha ? 1 : 0;
}

}  // namespace

ChaosMetrics stride_chaos(const std::vector<double>& lengths, const EvalParams& p, std::uint64_t seed) {
  ChaosMetrics c;
  c.mean = c.cv = c.return_slope = c.sampen = c.lyapunov = c.prediction_error = c.p_value = kNaN;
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

  // Lyapunov exponent and prediction error, ranked against the surrogates when there is no period
  if (n >= static_cast<std::size_t>(p.lyapunov_min_n)) {
    LyapunovOptions o{p.lyapunov_dim, p.lyapunov_delay, p.lyapunov_theiler, p.lyapunov_fit_start,
                      p.lyapunov_fit_end};
    c.lyapunov = lyapunov_rosenstein(lengths, o);
    c.prediction_error = prediction_error(lengths, o, p.prediction_neighbours);
    if (std::isfinite(c.lyapunov) && c.period == 0) rank_against_surrogates(lengths, p, o, seed, c);
  }
  c.chaotic = chaotic_verdict(c, p);
  return c;
}

}  // namespace hop
