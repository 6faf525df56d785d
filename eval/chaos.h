// chaos.h: stride chaos metrics on a stride-length series (docs/evaluation.md defines each).
//
// All functions are pure and deterministic. Undefined results (series too short, zero variance
// where it matters) are NaN for reals and -1 for integers: they become empty CSV cells.
#pragma once

#include <cstdint>
#include <vector>

#include "params.h"

namespace hop {

/// Chaos metrics of one series. NaN / -1 = undefined (empty cell).
struct ChaosMetrics {
  double mean = 0;           ///< mean, same unit as the series (NaN when empty)
  double cv = 0;             ///< coefficient of variation SD / |mean| (sample SD)
  double return_slope = 0;   ///< least-squares slope of (x[n+1] - mean) on (x[n] - mean)
  int period = -1;           ///< smallest period k <= period_max, 0 = aperiodic, -1 = undefined
  double sampen = 0;         ///< SampEn(m, r * SD)
  double lyapunov = 0;       ///< largest Lyapunov exponent (Rosenstein), per stride
  double surrogate_mean = 0; ///< mean exponent of the shuffled surrogates
  double surrogate_sd = 0;   ///< SD of the surrogate exponents
  double linear_mean = 0;    ///< mean exponent of the linear (AR) surrogates; NaN when off
  double linear_sd = 0;      ///< SD of the linear-surrogate exponents
  int chaotic = -1;          ///< 1 chaotic, 0 not, -1 undefined
};

/// Every metric of the series `lengths`; `seed` drives the surrogate shuffles.
ChaosMetrics stride_chaos(const std::vector<double>& lengths, const EvalParams& p, std::uint64_t seed);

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

/// Smallest k in 1..kmax with RMS(x[n+k] - x[n]) / SD(x) < tol (population SD); 1 for a constant
/// series, 0 = aperiodic, -1 = undefined (N < 2 * kmax).
int smallest_period(const std::vector<double>& x, int kmax, double tol);

/// Least-squares slope of (x[n+1] - mean) on (x[n] - mean), mean over the whole series; NaN when
/// N < 3 or zero variance.
double return_map_slope(const std::vector<double>& x);

/// Least-squares AR(order) coefficients a of y, taken as zero-mean (no intercept): the a that
/// minimise sum over t = order .. N - 1 of (y[t] - sum_k a[k] y[t - 1 - k])^2, k = 0 .. order - 1
/// (a[0] is the lag-1 coefficient). Solved from the normal equations by Eigen's pivoted LDLT.
/// Empty when order < 1, N <= order, or the normal equations are singular (a pivot <= 1e-300).
std::vector<double> ar_coefficients(const std::vector<double>& y, int order);

/// A linear surrogate of x: an AR(order) model fitted to x by least squares, driven by its own
/// residuals shuffled with `seed`, then rank-remapped onto the values of x (so it has exactly the
/// distribution of x and about its autocorrelation up to lag `order`, but no nonlinear structure).
/// x itself when the fit is impossible (N <= 2 * order + 2 or a singular fit).
std::vector<double> linear_surrogate(const std::vector<double>& x, int order, std::uint64_t seed);

/// The series shuffled in place by Fisher-Yates with a portable generator (same result on every
/// platform and library, unlike std::shuffle).
void shuffle_series(std::vector<double>& x, std::uint64_t seed);

}  // namespace hop
