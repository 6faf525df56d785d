// chaos_test.cpp: stride chaos metrics against known maps and series.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "eval/chaos.h"
#include "tests/eval/chaos_series.h"
#include "tests/eval/synthetic.h"
#include "util/units.h"

using namespace hop;

namespace {

std::vector<double> logistic(double r, int n, int discard = 1000, double x = 0.3) {
  for (int i = 0; i < discard; ++i) x = r * x * (1 - x);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(x = r * x * (1 - x));
  return out;
}

std::vector<double> henon_x(int n) {
  double a = 0.1, b = 0.1;
  for (int i = 0; i < 1000; ++i) {
    double an = 1 - 1.4 * a * a + b;
    b = 0.3 * a;
    a = an;
  }
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    double an = 1 - 1.4 * a * a + b;
    b = 0.3 * a;
    a = an;
    out.push_back(a);
  }
  return out;
}

std::vector<double> white_noise(int n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> d(0.5, 0.02);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(d(g));
  return out;
}

LyapunovOptions defaults() {
  EvalParams p;
  return {p.lyapunov_dim, p.lyapunov_delay, p.lyapunov_theiler, p.lyapunov_fit_start, p.lyapunov_fit_end};
}

}  // namespace

TEST_CASE("chaos: Rosenstein exponent of the logistic map r = 4 is ln 2", "[eval][chaos]") {
  double l = lyapunov_rosenstein(logistic(4.0, 500), defaults());
  CHECK(l == Approx(std::log(2.0)).epsilon(0.10));
}

TEST_CASE("chaos: Rosenstein exponent of the Henon map is 0.4192", "[eval][chaos]") {
  double l = lyapunov_rosenstein(henon_x(500), defaults());
  CHECK(l == Approx(0.4192).epsilon(0.15));
}

TEST_CASE("chaos: a stable period-2 orbit has no positive exponent", "[eval][chaos]") {
  // neighbours sit on the same orbit point up to rounding: the log distance does not grow
  double l = lyapunov_rosenstein(logistic(3.2, 200), defaults());
  INFO("exponent " << l);
  CHECK((std::isnan(l) || l < 0.05));
}

TEST_CASE("chaos: too short series give no exponent", "[eval][chaos]") {
  CHECK(std::isnan(lyapunov_rosenstein(logistic(4.0, 12), defaults())));
  CHECK(std::isnan(lyapunov_rosenstein({}, defaults())));
}

TEST_CASE("chaos: white noise has a positive exponent but is not chaotic", "[eval][chaos]") {
  EvalParams p;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ChaosMetrics c = stride_chaos(white_noise(300, seed), p, 77 + seed);
    REQUIRE(std::isfinite(c.lyapunov));
    CHECK(c.lyapunov > 0);  // noise has a positive Rosenstein slope too...
    CHECK(c.period == 0);
    CHECK(c.surrogates == 39);
    CHECK(c.p_value > p.chaos_alpha);  // ...but no more than its surrogates
    CHECK(c.chaotic == 0);
    CHECK(c.prediction_error > 0.9);   // and nothing to predict
  }
}

TEST_CASE("chaos: the logistic map r = 4 is chaotic: both ranks are 0", "[eval][chaos]") {
  EvalParams p;
  ChaosMetrics c = stride_chaos(logistic(4.0, 300), p, 5);
  CHECK(c.period == 0);
  CHECK(c.lyapunov_rank == 0);
  CHECK(c.prediction_rank == 0);
  CHECK(c.p_value == Approx(1.0 / 40));
  CHECK(c.prediction_error < 0.2);
  CHECK(c.chaotic == 1);
  CHECK(std::isfinite(c.sampen));
}

TEST_CASE("chaos: the test's p-value is the larger of the two rank p-values", "[eval][chaos]") {
  CHECK(chaos_test_p(39, 0, 0) == Approx(0.025));
  CHECK(chaos_test_p(39, 1, 0) == Approx(0.05));
  CHECK(chaos_test_p(39, 0, 2) == Approx(0.075));
  CHECK(chaos_test_p(19, 19, 3) == Approx(1.0));
  CHECK(std::isnan(chaos_test_p(0, 0, 0)));
  CHECK(std::isnan(chaos_test_p(39, -1, 0)));
}

TEST_CASE("chaos: logistic orbits r = 3.2 and 3.5 have periods 2 and 4", "[eval][chaos]") {
  auto p2 = logistic(3.2, 64);
  CHECK(smallest_period(p2, 0, 0.05) == 2);
  CHECK(std::min(p2[0], p2[1]) == Approx(0.5130).margin(1e-4));
  CHECK(std::max(p2[0], p2[1]) == Approx(0.7995).margin(1e-4));
  CHECK(smallest_period(logistic(3.5, 64), 0, 0.05) == 4);
  CHECK(smallest_period(logistic(4.0, 64), 0, 0.05) == 0);
  CHECK(smallest_period(std::vector<double>(20, 0.5), 0, 0.05) == 1);
  CHECK(smallest_period(logistic(3.2, 7), 0, 0.05) == -1);  // fewer than 8 strides
  CHECK(smallest_period(logistic(3.5, 64), 3, 0.05) == 0);  // kmax caps the periods tried
}

TEST_CASE("chaos: periods 2, 3, 14 and 60 are found at 400 strides with 3 % noise", "[eval][chaos]") {
  for (int period : {2, 3, 14, 60})
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      INFO("period " << period << " seed " << seed);
      CHECK(smallest_period(chaos_series::noisy_period(period, 0.03, 400, seed), 0, 0.05) == period);
    }
  // 60 is more than a quarter of 200 strides: not sought there
  CHECK(smallest_period(chaos_series::noisy_period(60, 0.03, 200, 1), 0, 0.05) == 0);
  // 20 % noise is no period
  CHECK(smallest_period(chaos_series::noisy_period(14, 0.2, 400, 1), 0, 0.05) == 0);
}

TEST_CASE("chaos: the period is sought in the second half, where the run has settled", "[eval][chaos]") {
  // a chaotic first half, then a period-5 orbit
  std::vector<double> x = logistic(4.0, 200), tail = chaos_series::noisy_period(5, 0.0, 200, 3);
  x.insert(x.end(), tail.begin(), tail.end());
  CHECK(smallest_period(x, 0, 0.05) == 5);
  ChaosMetrics c = stride_chaos(x, EvalParams{}, 1);
  CHECK(c.period == 5);
  CHECK(c.chaotic == 0);
  CHECK(std::isnan(c.p_value));  // no test of a periodic series
}

TEST_CASE("chaos: periodic stride series is periodic, not chaotic", "[eval][chaos]") {
  EvalParams p;
  std::vector<double> x;
  for (int i = 0; i < 120; ++i) x.push_back(i % 3 == 0 ? 0.52 : i % 3 == 1 ? 0.48 : 0.55);
  ChaosMetrics c = stride_chaos(x, p, 1);
  CHECK(c.period == 3);
  CHECK(c.chaotic == 0);
  CHECK(c.sampen == Approx(0.0).margin(1e-12));
  CHECK(c.return_slope < 0);
}

TEST_CASE("chaos: sample entropy of the reference series is ln 2", "[eval][chaos]") {
  std::vector<double> x = {0, 1, 5, 4, 1, 0, 1, 5, 3};
  double mean = 0, ss = 0;
  for (double v : x) mean += v / x.size();
  for (double v : x) ss += (v - mean) * (v - mean);
  double sd = std::sqrt(ss / (x.size() - 1));
  CHECK(sample_entropy(x, 2, 0.2 * sd) == Approx(std::log(2.0)).epsilon(1e-12));
}

TEST_CASE("chaos: sample entropy of a periodic series is 0, of noise about 2.19", "[eval][chaos]") {
  std::vector<double> per;
  for (int i = 0; i < 200; ++i) per.push_back(std::sin(2 * kPi * i / 10.0));
  CHECK(sample_entropy(per, 2, 0.1) == Approx(0.0).margin(1e-12));
  auto wn = white_noise(3000, 9);
  double mean = 0, ss = 0;
  for (double v : wn) mean += v / wn.size();
  for (double v : wn) ss += (v - mean) * (v - mean);
  CHECK(sample_entropy(wn, 2, 0.2 * std::sqrt(ss / (wn.size() - 1))) == Approx(2.185).epsilon(0.05));
}

TEST_CASE("chaos: undefined sample entropy is NaN", "[eval][chaos]") {
  CHECK(std::isnan(sample_entropy({1, 2, 3}, 2, 0.5)));         // N <= m + 1
  CHECK(std::isnan(sample_entropy({0, 10, 20, 30, 40, 50}, 2, 1)));  // no matches at all
}

TEST_CASE("chaos: short series give empty metrics", "[eval][chaos]") {
  EvalParams p;
  ChaosMetrics none = stride_chaos({}, p, 1);
  CHECK(std::isnan(none.mean));
  CHECK(std::isnan(none.cv));
  CHECK(none.period == -1);
  CHECK(none.chaotic == -1);

  ChaosMetrics few = stride_chaos({0.5, 0.6, 0.55}, p, 1);
  CHECK(few.mean == Approx(0.55));
  CHECK(std::isnan(few.cv));
  CHECK(std::isnan(few.return_slope));
  CHECK(few.period == -1);

  // 40 strides (a 40 s run): CV, slope and period but no entropy or exponent
  ChaosMetrics mid = stride_chaos(white_noise(40, 4), p, 1);
  CHECK(std::isfinite(mid.cv));
  CHECK(std::isfinite(mid.return_slope));
  CHECK(mid.period == 0);
  CHECK(std::isnan(mid.sampen));
  CHECK(std::isnan(mid.lyapunov));
  CHECK(mid.chaotic == -1);

  // a non-finite length spoils the whole series
  ChaosMetrics bad = stride_chaos({0.5, NAN, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5}, p, 1);
  CHECK(std::isnan(bad.mean));
}

TEST_CASE("chaos: CV and return-map slope by hand", "[eval][chaos]") {
  EvalParams p;
  p.stride_min_n = 4;
  // alternating series: slope -1 (up to the end effect), CV = SD / mean
  std::vector<double> x = {0.4, 0.6, 0.4, 0.6, 0.4, 0.6};
  ChaosMetrics c = stride_chaos(x, p, 1);
  double sd = std::sqrt(6 * 0.01 / 5);
  CHECK(c.cv == Approx(sd / 0.5));
  CHECK(c.return_slope == Approx(-1.0));
  CHECK(c.period == -1);  // 6 < 2 * 8
}

TEST_CASE("chaos: the test is deterministic for a seed", "[eval][chaos]") {
  EvalParams p;
  auto x = chaos_series::stride_map(130, 4);
  ChaosMetrics a = stride_chaos(x, p, 42), b = stride_chaos(x, p, 42);
  CHECK(a.lyapunov_rank == b.lyapunov_rank);
  CHECK(a.prediction_rank == b.prediction_rank);
  CHECK(a.p_value == b.p_value);
  // another seed draws other surrogates
  SplitMix64 g1(1), g2(1), g3(2);
  const CopulaNull null(x, 2);
  const auto s1 = null.draw(g1), s2 = null.draw(g2), s3 = null.draw(g3);
  CHECK(s1 == s2);
  CHECK(s1 != s3);
}

namespace {

using synth::ar1;

double lag1(const std::vector<double>& x) {
  double m = 0, num = 0, den = 0;
  for (double v : x) m += v / x.size();
  for (std::size_t i = 0; i + 1 < x.size(); ++i) num += (x[i] - m) * (x[i + 1] - m);
  for (double v : x) den += (v - m) * (v - m);
  return num / den;
}

}  // namespace

TEST_CASE("chaos: a copula surrogate keeps the values and the autocorrelation", "[eval][chaos]") {
  auto x = ar1(-0.7, 400, 3);
  auto s = copula_surrogate(x, 2, 9);
  auto xs = x, ss = s;
  std::sort(xs.begin(), xs.end());
  std::sort(ss.begin(), ss.end());
  CHECK(xs == ss);
  CHECK(s != x);
  CHECK(lag1(s) == Approx(lag1(x)).margin(0.12));
  CHECK(lag1(x) < -0.6);
  // of a skewed series (exp of AR(1) 0.9) too: the ranks carry the correlation
  auto e = chaos_series::exp_ar1(0.9, 400, 5);
  CHECK(lag1(copula_surrogate(e, 2, 3)) == Approx(lag1(e)).margin(0.12));
  // too short for an AR(2) fit, or constant: the series itself
  std::vector<double> tiny = {1, 2, 3, 4, 5};
  CHECK(copula_surrogate(tiny, 2, 1) == tiny);
  CHECK(!CopulaNull(std::vector<double>(50, 0.5), 2).ok());
}

TEST_CASE("chaos: the copula null fits the Gaussianised ranks and refuses a non-stationary fit", "[eval][chaos]") {
  // a monotone transform does not change the null
  auto x = ar1(0.6, 2000, 8);
  std::vector<double> ex;
  for (double v : x) ex.push_back(std::exp(10 * v));
  const CopulaNull a(x, 2), b(ex, 2);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a.coefficients() == b.coefficients());
  CHECK(a.coefficients()[0] == Approx(0.6).margin(0.05));
  CHECK(a.coefficients()[1] == Approx(0.0).margin(0.05));
  // a linear trend fits a unit root: no stationary null
  std::vector<double> trend;
  for (int i = 0; i < 200; ++i) trend.push_back(0.01 * i);
  CHECK(!CopulaNull(trend, 2).ok());
}

TEST_CASE("chaos: standard_normal has mean 0, SD 1 and normal tails", "[eval][chaos]") {
  SplitMix64 g(12);
  const int n = 200000;
  double s = 0, s2 = 0;
  int beyond = 0;
  for (int i = 0; i < n; ++i) {
    const double z = standard_normal(g);
    s += z, s2 += z * z, beyond += std::fabs(z) > 1.959964;
  }
  CHECK(s / n == Approx(0).margin(0.01));
  CHECK(s2 / n == Approx(1).margin(0.01));
  CHECK(static_cast<double>(beyond) / n == Approx(0.05).margin(0.003));
}

TEST_CASE("chaos: the local-constant prediction error is small on maps and about 1 on noise", "[eval][chaos]") {
  const LyapunovOptions o = defaults();
  CHECK(prediction_error(logistic(4.0, 400), o, 4) < 0.1);
  CHECK(prediction_error(henon_x(400), o, 4) < 0.25);
  CHECK(prediction_error(white_noise(400, 2), o, 4) > 0.95);
  CHECK(std::isnan(prediction_error(std::vector<double>(100, 0.5), o, 4)));  // no variance
  CHECK(std::isnan(prediction_error(logistic(4.0, 6), o, 4)));              // too short
}

namespace {

// false alarms allowed among m series at level alpha: alpha + 2 standard errors
int allowed(int m, double alpha) { return static_cast<int>(std::floor(m * alpha + 2 * std::sqrt(m * alpha * (1 - alpha)))); }

// every linear null of chaos_series, m series of n strides: at most alpha + 2 SE flagged
void check_false_alarms(std::size_t n, int m) {
  const EvalParams p;
  for (const chaos_series::Generator& g : chaos_series::linear_nulls()) {
    INFO(g.name << ", " << n << " strides");
    CHECK(chaos_series::flagged(g, n, m, p) <= allowed(m, p.chaos_alpha));
  }
}

}  // namespace

TEST_CASE("chaos: false alarms on the linear nulls are at most alpha + 2 SE at 130 strides", "[eval][chaos]") {
  check_false_alarms(130, 100);
}

TEST_CASE("chaos: false alarms on the linear nulls are at most alpha + 2 SE at 400 strides", "[eval][chaos]") {
  check_false_alarms(400, 30);
}

TEST_CASE("chaos: the surrogate generator does not reject its own output more than alpha + 2 SE", "[eval][chaos]") {
  // surrogates of the null fitted to a linear and to a chaotic series, tested again
  const EvalParams p;
  const int m = 100;
  CHECK(chaos_series::self_flagged(chaos_series::ar2(0.9, 0, 130, 3), m, p) <= allowed(m, p.chaos_alpha));
  CHECK(chaos_series::self_flagged(chaos_series::logistic(4.0, 130, 3), m, p) <= allowed(m, p.chaos_alpha));
}

TEST_CASE("chaos: the test finds the logistic map r = 4 and the Henon map at 130 strides in 90 %", "[eval][chaos]") {
  const EvalParams p;
  const int m = 50;
  for (std::size_t k : {0u, 1u}) {
    const chaos_series::Generator& g = chaos_series::chaotic_maps()[k];
    INFO(g.name);
    CHECK(chaos_series::flagged(g, 130, m, p) >= 45);
  }
}

TEST_CASE("chaos: the Henon map is chaotic, its exponent above every surrogate's", "[eval][chaos]") {
  ChaosMetrics c = stride_chaos(henon_x(300), EvalParams{}, 3);
  CHECK(c.chaotic == 1);
  CHECK(c.lyapunov_rank == 0);
  CHECK(c.p_value <= 0.05);
}

namespace {

// AR(2) noise: y[t] = a1 y[t-1] + a2 y[t-2] + e, zero mean
std::vector<double> ar2(double a1, double a2, int n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> d(0, 1);
  std::vector<double> y;
  double y1 = 0, y2 = 0;
  for (int i = 0; i < n + 200; ++i) {
    double v = a1 * y1 + a2 * y2 + d(g);
    y2 = y1;
    y1 = v;
    if (i >= 200) y.push_back(v);
  }
  return y;
}

}  // namespace

TEST_CASE("chaos: the AR fit recovers the coefficients of a noise-free AR(2) series", "[eval][chaos]") {
  // a sampled sine obeys y[t] = 2 cos(w) y[t-1] - y[t-2] exactly
  const double w = 0.7;
  std::vector<double> y;
  for (int i = 0; i < 60; ++i) y.push_back(std::sin(w * i + 0.3));
  std::vector<double> a = ar_coefficients(y, 2);
  REQUIRE(a.size() == 2);
  CHECK(a[0] == Approx(2 * std::cos(w)).margin(1e-9));
  CHECK(a[1] == Approx(-1.0).margin(1e-9));
}

TEST_CASE("chaos: the AR fit recovers known AR(2) coefficients from noise", "[eval][chaos]") {
  // standard error of each coefficient about sqrt((1 - a2^2) / n) = 0.007 here
  std::vector<double> y = ar2(0.6, -0.3, 20000, 17);
  std::vector<double> a = ar_coefficients(y, 2);
  REQUIRE(a.size() == 2);
  CHECK(a[0] == Approx(0.6).margin(0.03));
  CHECK(a[1] == Approx(-0.3).margin(0.03));
  // an AR(3) fit of the same series finds no third lag
  std::vector<double> a3 = ar_coefficients(y, 3);
  REQUIRE(a3.size() == 3);
  CHECK(a3[0] == Approx(0.6).margin(0.03));
  CHECK(a3[1] == Approx(-0.3).margin(0.03));
  CHECK(a3[2] == Approx(0.0).margin(0.03));
}

TEST_CASE("chaos: the AR fit is empty when it is impossible", "[eval][chaos]") {
  CHECK(ar_coefficients(std::vector<double>(50, 0.0), 2).empty());  // singular normal equations
  CHECK(ar_coefficients({1, 2}, 2).empty());                         // N <= order
  CHECK(ar_coefficients({1, 2, 3, 4}, 0).empty());                   // no order
}

namespace scan_reference {

// the neighbour searches as first written, scanning every pair: the fast ones must give their figures
double lyapunov_rosenstein(const std::vector<double>& x, const LyapunovOptions& o) {
  if (o.dim < 1 || o.delay < 1 || o.fit_end <= o.fit_start || o.fit_start < 0) return std::nan("");
  const long span = static_cast<long>(o.dim - 1) * o.delay;
  const long usable = static_cast<long>(x.size()) - span - o.fit_end;
  if (usable < 10) return std::nan("");
  auto dist2 = [&](long i, long j) {
    double s = 0;
    for (int d = 0; d < o.dim; ++d) {
      double e = x[static_cast<std::size_t>(i + d * o.delay)] - x[static_cast<std::size_t>(j + d * o.delay)];
      s += e * e;
    }
    return s;
  };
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
      if (d > 0) sum_log[static_cast<std::size_t>(k)] += 0.5 * std::log(d), ++count[static_cast<std::size_t>(k)];
    }
  }
  double sk = 0, sy = 0, skk = 0, sky = 0;
  int n = 0;
  for (int k = o.fit_start; k <= o.fit_end; ++k) {
    long c = count[static_cast<std::size_t>(k)];
    if (c < 10) return std::nan("");
    double y = sum_log[static_cast<std::size_t>(k)] / static_cast<double>(c);
    sk += k, sy += y, skk += double(k) * k, sky += k * y, ++n;
  }
  double den = n * skk - sk * sk;
  return den > 0 ? (n * sky - sk * sy) / den : std::nan("");
}

double prediction_error(const std::vector<double>& x, const LyapunovOptions& o, int neighbours) {
  if (o.dim < 1 || o.delay < 1 || neighbours < 1 || o.theiler < 0) return std::nan("");
  const long n = static_cast<long>(x.size()), span = static_cast<long>(o.dim - 1) * o.delay;
  const long first = span, last = n - 2;
  if (last - first + 1 < neighbours + 2 * o.theiler + 2) return std::nan("");
  double m = 0, v = 0;
  for (double a : x) m += a;
  m /= static_cast<double>(x.size());
  for (double a : x) v += (a - m) * (a - m);
  const double sd = std::sqrt(v / static_cast<double>(x.size()));
  if (!(sd > 0)) return std::nan("");
  auto dist2 = [&](long i, long j) {
    double s = 0;
    for (int d = 0; d < o.dim; ++d) {
      const double e = x[static_cast<std::size_t>(i - d * o.delay)] - x[static_cast<std::size_t>(j - d * o.delay)];
      s += e * e;
    }
    return s;
  };
  const std::size_t k = static_cast<std::size_t>(neighbours);
  std::vector<std::pair<double, long>> best;
  double sum2 = 0;
  long count = 0;
  for (long i = first; i <= last; ++i) {
    best.clear();
    for (long j = first; j <= last; ++j) {
      if (std::labs(i - j) <= o.theiler || j == i) continue;
      const std::pair<double, long> c{dist2(i, j), j};
      if (best.size() == k && !(c < best.back())) continue;
      best.insert(std::upper_bound(best.begin(), best.end(), c), c);
      if (best.size() > k) best.pop_back();
    }
    double pred = 0;
    for (const auto& b : best) pred += x[static_cast<std::size_t>(b.second + 1)];
    const double e = x[static_cast<std::size_t>(i + 1)] - pred / static_cast<double>(best.size());
    sum2 += e * e;
    ++count;
  }
  return std::sqrt(sum2 / static_cast<double>(count)) / sd;
}

// the same bits (NaN included)
bool same_bits(double a, double b) {
  std::uint64_t ua, ub;
  std::memcpy(&ua, &a, sizeof a), std::memcpy(&ub, &b, sizeof b);
  return ua == ub;
}

// named test series of n values, many with exact ties
std::vector<std::pair<std::string, std::vector<double>>> series(int n) {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  out.emplace_back("white noise", white_noise(n, 11));
  out.emplace_back("AR(1) 0.7", chaos_series::ar2(0.7, 0, static_cast<std::size_t>(n), 12));
  out.emplace_back("logistic r = 4", logistic(4.0, n));
  std::vector<double> periodic, rounded = logistic(4.0, n), stretch = white_noise(n, 13), levels;
  for (int i = 0; i < n; ++i) periodic.push_back(0.5 + 0.1 * ((i % 3) - 1) + 0.01 * (i % 7 == 0));
  out.emplace_back("periodic", periodic);
  for (double& v : rounded) v = std::round(v * 100) / 100;
  out.emplace_back("logistic rounded to 2 decimals", rounded);
  for (int i = n / 4; i < n / 2; ++i) stretch[static_cast<std::size_t>(i)] = 0.5;
  out.emplace_back("noise with a constant stretch", stretch);
  SplitMix64 g(14);
  for (int i = 0; i < n; ++i) levels.push_back(static_cast<double>(g.next() % 4));
  out.emplace_back("four levels", levels);
  std::vector<double> broken = white_noise(n, 15);
  broken[static_cast<std::size_t>(n / 3)] = std::nan(""), broken[static_cast<std::size_t>(n / 2)] = INFINITY;
  out.emplace_back("noise with a NaN and an infinity", broken);
  return out;
}

}  // namespace scan_reference

TEST_CASE("chaos: the fast neighbour search gives the scan's figures bit for bit", "[eval][chaos]") {
  using namespace scan_reference;
  long compared = 0, finite = 0;
  for (int dim : {1, 2, 3})
    for (int delay : {1, 2})
      for (int theiler : {0, 1, 5}) {
        const LyapunovOptions o{dim, delay, theiler, 1, 4};
        const int span = (dim - 1) * delay, smallest = 10 + o.fit_end + span;  // 10 usable vectors
        for (int n : {smallest - 1, smallest, smallest + 1, 37, 120, 800}) {
          if (n == 800 && !(dim == 2 && delay == 1) && theiler != 1) continue;  // the long scans, fewer
          for (const auto& [name, x] : series(n)) {
            INFO(name << ", N " << n << ", dim " << dim << ", delay " << delay << ", theiler " << theiler);
            const double l = hop::lyapunov_rosenstein(x, o), l_ref = scan_reference::lyapunov_rosenstein(x, o);
            CHECK(same_bits(l, l_ref));
            finite += std::isfinite(l_ref);
            for (int k : {1, 4, 10}) {
              INFO("neighbours " << k);
              const double p = hop::prediction_error(x, o, k), p_ref = scan_reference::prediction_error(x, o, k);
              CHECK(same_bits(p, p_ref));
              finite += std::isfinite(p_ref);
            }
            compared += 4;
          }
        }
      }
  INFO(finite << " of " << compared << " figures finite");
  CHECK(finite > compared / 2);  // the comparison is not all NaN
}
