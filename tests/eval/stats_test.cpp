// stats_test.cpp: Wilson interval, McNemar exact test, Holm adjustment.
#include <catch2/catch.hpp>

#include <cmath>

#include "eval/stats.h"

using namespace hop;

TEST_CASE("stats: Wilson 95 % intervals of the reference values", "[eval][stats]") {
  Interval a = wilson_interval(0, 10);
  CHECK(a.low == 0.0);
  CHECK(a.high == Approx(0.2775).margin(5e-5));
  Interval b = wilson_interval(5, 10);
  CHECK(b.low == Approx(0.2366).margin(5e-5));
  CHECK(b.high == Approx(0.7634).margin(5e-5));
  Interval c = wilson_interval(81, 263);
  CHECK(c.low == Approx(0.2553).margin(5e-5));
  CHECK(c.high == Approx(0.3662).margin(5e-5));
  Interval d = wilson_interval(10, 10);
  CHECK(d.high == 1.0);
  CHECK(d.low == Approx(1 - 0.2775).margin(5e-5));
}

TEST_CASE("stats: Wilson interval of no runs is undefined", "[eval][stats]") {
  Interval e = wilson_interval(0, 0);
  CHECK(std::isnan(e.low));
  CHECK(std::isnan(e.high));
}

TEST_CASE("stats: McNemar exact two-sided p", "[eval][stats]") {
  CHECK(mcnemar_exact_p(10, 2) == Approx(0.038574).margin(5e-7));
  CHECK(mcnemar_exact_p(2, 10) == Approx(0.038574).margin(5e-7));
  CHECK(mcnemar_exact_p(0, 0) == 1.0);
  CHECK(mcnemar_exact_p(3, 3) == 1.0);
  CHECK(mcnemar_exact_p(0, 5) == Approx(2.0 / 32));
  CHECK(mcnemar_exact_p(4, 5) == 1.0);  // 2 * P(X <= 4 | 9) = 1
  // large counts stay finite and tiny
  double p = mcnemar_exact_p(100, 3000);
  CHECK(p >= 0.0);
  CHECK(p < 1e-300);
  CHECK(mcnemar_exact_p(1500, 1520) > 0.5);
}

TEST_CASE("stats: Holm adjustment by hand", "[eval][stats]") {
  // sorted 0.01, 0.02, 0.03, 0.5: 4*0.01 = 0.04, 3*0.02 = 0.06, 2*0.03 = 0.06, 1*0.5 = 0.5
  std::vector<double> adj = holm_adjust({0.03, 0.5, 0.01, 0.02});
  REQUIRE(adj.size() == 4);
  CHECK(adj[0] == Approx(0.06));
  CHECK(adj[1] == Approx(0.5));
  CHECK(adj[2] == Approx(0.04));
  CHECK(adj[3] == Approx(0.06));
  // monotone step-down: a smaller raw p never gets a larger adjusted p than a bigger one
  std::vector<double> m = holm_adjust({0.04, 0.045});
  CHECK(m[0] == Approx(0.08));
  CHECK(m[1] == Approx(0.08));
  // capped at 1, and empty input
  CHECK(holm_adjust({0.6, 0.7})[0] == 1.0);
  CHECK(holm_adjust({}).empty());
}

TEST_CASE("stats: mean interval is mean ± z·s/√n, undefined bounds under two values", "[eval][stats]") {
  const MeanInterval m = mean_interval({1.0, 2.0, 3.0, 4.0});
  const double h = 1.959963984540054 * std::sqrt(5.0 / 3.0) / 2.0;
  CHECK(m.n == 4);
  CHECK(m.mean == Approx(2.5));
  CHECK(m.low == Approx(2.5 - h));
  CHECK(m.high == Approx(2.5 + h));
  const MeanInterval one = mean_interval({7.0});
  CHECK(one.mean == 7.0);
  CHECK(std::isnan(one.low));
  CHECK(std::isnan(mean_interval({}).mean));
}

TEST_CASE("stats: Welch difference of two samples with its normal interval", "[eval][stats]") {
  // variances 2 and 0: the half-width is z·√(2/2 + 0/3) = z
  const MeanInterval d = welch_difference({3.0, 5.0}, {1.0, 1.0, 1.0});
  CHECK(d.n == 5);
  CHECK(d.mean == Approx(3.0));
  CHECK(d.low == Approx(3.0 - 1.959963984540054));
  CHECK(d.high == Approx(3.0 + 1.959963984540054));
  CHECK(std::isnan(welch_difference({1.0}, {1.0, 2.0}).mean));
}
