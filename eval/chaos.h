// chaos.h: stride chaos metrics on a stride-length series and the chaos test.
//
// All functions are pure and deterministic. Undefined results (series too short, zero variance
// where it matters) are NaN for reals and -1 for integers: they become empty CSV cells.
#pragma once

#include <cstdint>
#include <vector>

#include "params.h"
#include "util/rng.h"

namespace hop {

/// Chaos metrics of one series and the chaos test's verdict (docs/evaluation.md, "Stride chaos").
/// NaN / -1 = undefined (empty cell).
struct ChaosMetrics {
  double mean = 0;            ///< mean, same unit as the series (NaN when empty)
  double cv = 0;              ///< coefficient of variation SD / |mean| (sample SD)
  double return_slope = 0;    ///< least-squares slope of (x[n+1] - mean) on (x[n] - mean)
  int period = -1;            ///< smallest period of the second half (smallest_period), 0 = none, -1 = undefined
  double sampen = 0;          ///< SampEn(m, r * SD)
  double lyapunov = 0;        ///< largest Lyapunov exponent (Rosenstein), per stride
  double prediction_error = 0;  ///< local-constant one-step prediction error / SD (prediction_error)
  int surrogates = 0;         ///< Gaussian-copula AR surrogates the series was tested against
  int lyapunov_rank = -1;     ///< surrogates whose exponent is at or above the series' (undefined counts)
  int prediction_rank = -1;   ///< surrogates whose prediction error is at or below the series' (undefined counts)
  double p_value = 0;         ///< the test's p-value (chaos_test_p); NaN when periodic or undefined
  int chaotic = -1;           ///< 1: no period, exponent > 0 and p_value <= eval.chaos_alpha; 0 not; -1 undefined
};

/// Every metric of the series `lengths` and the chaos test; `seed` drives the surrogates.
ChaosMetrics stride_chaos(const std::vector<double>& lengths, const EvalParams& p, std::uint64_t seed);

/// The chaos test's p-value from the ranks of the series among `surrogates`: the larger of the two
/// one-sided rank-test p-values (1 + lyapunov_rank) / (surrogates + 1) and
/// (1 + prediction_rank) / (surrogates + 1). Both tests must reject (an intersection-union test),
/// so under the null the chance that p <= alpha is at most alpha. NaN when surrogates < 1.
double chaos_test_p(int surrogates, int lyapunov_rank, int prediction_rank);

/// Sample entropy SampEn(m, r) after Richman and Moorman (2000): -ln(A/B), with B the pairs of
/// length-m templates within Chebyshev distance r and A the same for length m + 1, both over the
/// first N - m templates, self-matches excluded. NaN when A or B is 0 or N <= m + 1.
double sample_entropy(const std::vector<double>& x, int m, double r);

/// Options of the Rosenstein estimate.
struct LyapunovOptions {
  int dim = 2;        ///< embedding dimension
  int delay = 1;      ///< embedding delay, samples
  int theiler = 1;    ///< neighbours must satisfy |i - j| > theiler
  int fit_start = 1;  ///< first divergence step k of the slope fit
  int fit_end = 4;    ///< last divergence step k of the slope fit
};

/// Largest Lyapunov exponent after Rosenstein, Collins and De Luca (1993): delay embedding, each
/// point's nearest neighbour (Euclidean, outside the Theiler window), mean log distance after k
/// steps, least-squares slope over k in [fit_start, fit_end]. Per sample. NaN when too short
/// (fewer than 10 usable pairs) or when no pair has a nonzero distance.
double lyapunov_rosenstein(const std::vector<double>& x, const LyapunovOptions& o);

/// The smallest period of the second half h = x[N/2 ..] of the series (where a run has settled):
/// the smallest k in 1..K with RMS(h[n+k] - h[n]) / SD(h) < tol (population SD), K = N/4, or kmax
/// when 0 < kmax < N/4. 1 for a constant h, 0 = no period up to K, -1 = undefined (N < 8).
int smallest_period(const std::vector<double>& x, int kmax, double tol);

/// Local-constant one-step prediction error: each point of the delay embedding (dim, delay) is
/// predicted as the mean of the next values of its `neighbours` nearest points (Euclidean, outside
/// the Theiler window, ties by index); the RMS of the errors over all points divided by the
/// population SD of x. Deterministic structure gives a small error; noise about 1. NaN when fewer
/// than neighbours + 2 * theiler + 2 points can be predicted, or zero variance.
double prediction_error(const std::vector<double>& x, const LyapunovOptions& o, int neighbours);

/// Least-squares slope of (x[n+1] - mean) on (x[n] - mean), mean over the whole series; NaN when
/// N < 3 or zero variance.
double return_map_slope(const std::vector<double>& x);

/// Least-squares AR(order) coefficients a of y, taken as zero-mean (no intercept): the a that
/// minimise sum over t = order .. N - 1 of (y[t] - sum_k a[k] y[t - 1 - k])^2, k = 0 .. order - 1
/// (a[0] is the lag-1 coefficient). Solved from the normal equations by Eigen's pivoted LDLT.
/// Empty when order < 1, N <= order, or the normal equations are singular (a pivot <= 1e-300).
std::vector<double> ar_coefficients(const std::vector<double>& y, int order);

/// The Gaussian-copula AR(order) null of a series: its ranks mapped to Gaussian quantiles
/// Phi^-1((r + 0.5) / N), an AR(order) model fitted to those by least squares (ar_coefficients).
/// A surrogate runs the model with Gaussian innovations (after a burn-in of 200 from zero) and maps
/// its ranks back onto the series' own sorted values: the series' distribution and about its
/// linear correlation, no nonlinear structure. Unusable (ok() false) when N <= 2 * order + 2, the
/// fit is singular or the fitted model is not stationary (a root of modulus >= 1).
class CopulaNull {
 public:
  CopulaNull(const std::vector<double>& x, int order);
  bool ok() const { return !a_.empty(); }
  /// A surrogate drawn with random numbers from `rng` (SplitMix64); empty when !ok().
  std::vector<double> draw(SplitMix64& rng) const;
  /// The fitted AR coefficients of the Gaussianised ranks (a[0] the lag-1 one); empty when !ok().
  const std::vector<double>& coefficients() const { return a_; }

 private:
  std::vector<double> sorted_;  ///< the series' values, ascending
  std::vector<double> a_;       ///< AR coefficients
};

/// One surrogate of x from its CopulaNull, drawn with a generator seeded with `seed`; x itself when
/// the null is unusable.
std::vector<double> copula_surrogate(const std::vector<double>& x, int order, std::uint64_t seed);

/// Standard normal variate from a SplitMix64 generator: Phi^-1 of a uniform in (0, 1) (53 bits, a
/// half-step away from 0 and 1), so the same on every platform.
double standard_normal(SplitMix64& rng);

}  // namespace hop
