// stats.h: fall-rate intervals (Wilson), paired tests (McNemar exact, Holm) and normal intervals of
// means and of differences of means.
#pragma once

#include <vector>

namespace hop {

/// A confidence interval [low, high]; both NaN when undefined.
struct Interval {
  double low, high;
};

/// Wilson score interval for a binomial proportion successes / n at the normal quantile z
/// (1.96 = 95 %). n = 0 gives NaN bounds; 0 and n successes give exactly 0 and 1 at the ends.
Interval wilson_interval(int successes, int n, double z = 1.959963984540054);

/// McNemar's exact test, two-sided: with b and c the discordant counts, p = min(1, 2 P(X <= min(b, c)))
/// for X ~ Binomial(b + c, 1/2). 1 when b + c = 0. Exact for any size (log-space sums).
double mcnemar_exact_p(int b, int c);

/// Holm's step-down adjustment of a family of p-values, returned in the input order:
/// sorted ascending, p'(i) = max over j <= i of min(1, (m - j) p(j)) (j from 0). NaN entries stay NaN
/// and do not count in m.
std::vector<double> holm_adjust(const std::vector<double>& p);

/// A mean over n values with its interval [low, high].
struct MeanInterval {
  int n = 0;
  double mean, low, high;
};

/// Mean of xs with the normal interval mean ± z·s/√n (s the sample standard deviation, n − 1 in its
/// denominator). The mean is NaN without values; the bounds are NaN with fewer than two.
MeanInterval mean_interval(const std::vector<double>& xs, double z = 1.959963984540054);

/// Difference of the means of two independent samples, mean(xs) − mean(ys), with the normal (Welch)
/// interval ± z·√(sx²/nx + sy²/ny); n is nx + ny. All NaN when either sample has fewer than two values.
MeanInterval welch_difference(const std::vector<double>& xs, const std::vector<double>& ys,
                              double z = 1.959963984540054);

}  // namespace hop
