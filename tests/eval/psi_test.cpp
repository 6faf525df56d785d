// psi_test.cpp: the posterior over (d50, slope, lapse) and the Psi choice — against brute force, and
// on synthetic designs whose falls are drawn from known logistic curves with a lapse: interval
// coverage of both samplers over 200 seeds, and the interval width at equal runs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "eval/boundary.h"
#include "eval/psi.h"
#include "terrain/difficulty.h"

using namespace hop;

namespace {

double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

// the test's own model: P(fall | d) = lapse / 2 + (1 - lapse) logistic(slope (d - d50))
struct Curve {
  double d50, slope, lapse;
  double p(double d) const { return 0.5 * lapse + (1 - lapse) / (1 + std::exp(-slope * (d - d50))); }
};

using Designs = std::vector<Curve>;

// three designs of one class, as a foot comparison would have them: steep boundaries, and shallow
// ones like the default batch's posterior slopes (2.4 .. 18)
const Designs kSteep = {{0.35, 25, 0.04}, {0.5, 25, 0.04}, {0.62, 25, 0.04}};
const Designs kShallow = {{0.45, 3, 0.04}, {0.6, 6, 0.04}, {0.75, 12, 0.04}};

// the grid sampler: terrain t at level t's van der Corput order over 11 levels, as batch_difficulties does
std::vector<double> grid_levels(int terrains) {
  std::vector<double> d;
  for (int t = 0; t < terrains; ++t) d.push_back(class_level(t, 11) / 10.0);
  return d;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct SamplerResult {
  int rows = 0, covered = 0, with_d50 = 0, closed = 0;
  std::vector<double> widths;  // closed intervals only; an open or missing one counts as width 1.5
};

// every design's trials on the same difficulties (one per terrain), falls drawn independently
std::vector<std::vector<Trial>> draw(const Designs& designs, const std::vector<double>& d, std::mt19937_64& g) {
  std::vector<std::vector<Trial>> out(designs.size());
  for (double x : d)
    for (std::size_t k = 0; k < designs.size(); ++k) out[k].push_back({x, uniform01(g) < designs[k].p(x)});
  return out;
}

// an open end of an interval bounds nothing on its side (it covers a true d50 beyond the grid)
void score(SamplerResult& res, const BoundaryRow& row, const Curve& truth) {
  ++res.rows;
  const bool closed = std::isfinite(row.d50_low) && std::isfinite(row.d50_high);
  res.with_d50 += std::isfinite(row.d50);
  res.closed += closed;
  res.covered += std::isfinite(row.d50) && !(row.d50_low > truth.d50) && !(truth.d50 > row.d50_high);
  res.widths.push_back(closed ? row.d50_high - row.d50_low : 1.5);
}

// the adaptive sampler: rounds of `round` terrains, each round's difficulties by psi_choose from
// the posteriors of all designs so far
std::vector<std::vector<Trial>> adaptive_trials(const PsiGrid& grid, const Designs& designs, int terrains, int round,
                                                std::mt19937_64& g) {
  std::vector<std::vector<Trial>> trials(designs.size());
  for (int done = 0; done < terrains; done += round) {
    std::vector<std::vector<double>> post;
    for (const std::vector<Trial>& t : trials) post.push_back(psi_posterior(grid, aggregate_levels(t)));
    const std::vector<double> d = psi_choose(grid, post, std::min(round, terrains - done));
    const std::vector<std::vector<Trial>> now = draw(designs, d, g);
    for (std::size_t k = 0; k < trials.size(); ++k) trials[k].insert(trials[k].end(), now[k].begin(), now[k].end());
  }
  return trials;
}

// both samplers on `designs` over `seeds` seeds, 40 terrains of one class each (about the default
// batch's 120 terrains over 3 classes), the adaptive one in rounds of 4: the grid data scored by the
// logistic fit and by the posterior, the adaptive data by the posterior. With `unpaired`, also the
// adaptive sampler with each design alone on 40 terrains of its own (its own difficulties: what the
// one difficulty for all designs costs)
struct Study {
  SamplerResult fixed, fixed_psi, adaptive, unpaired;
};
Study study(const Designs& designs, int seeds, bool unpaired = false) {
  const PsiGrid grid;
  const int terrains = 40;
  Study st;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937_64 g(5000 + seed);
    const std::vector<std::vector<Trial>> a = draw(designs, grid_levels(terrains), g);
    const std::vector<std::vector<Trial>> b = adaptive_trials(grid, designs, terrains, 4, g);
    for (std::size_t k = 0; k < designs.size(); ++k) {
      score(st.fixed, fit_boundary(a[k]), designs[k]);
      score(st.fixed_psi, psi_boundary(grid, a[k]), designs[k]);
      score(st.adaptive, psi_boundary(grid, b[k]), designs[k]);
    }
    for (std::size_t k = 0; unpaired && k < designs.size(); ++k)
      score(st.unpaired, psi_boundary(grid, adaptive_trials(grid, {designs[k]}, terrains, 4, g)[0]), designs[k]);
  }
  return st;
}

// the median width of each design's cells (the designs take turns in res.widths), as "w0 w1 w2"
std::string design_medians(const SamplerResult& res, std::size_t designs) {
  std::string out;
  for (std::size_t k = 0; k < designs; ++k) {
    std::vector<double> w;
    for (std::size_t r = k; r < res.widths.size(); r += designs) w.push_back(res.widths[r]);
    out += (k ? " " : "") + std::to_string(median(w));
  }
  return out;
}

// The information a run at d carries about d50, the curve known: I(d) = p'(d)^2 / (p (1 - p))
double fisher_info(const Curve& c, double d) {
  const double f = 1 / (1 + std::exp(-c.slope * (d - c.d50))), dp = (1 - c.lapse) * c.slope * f * (1 - f);
  return dp * dp / (c.p(d) * (1 - c.p(d)));
}

// the mean information of a run on the grid's 11 levels
double grid_info(const Curve& c) {
  double sum = 0;
  for (int level = 0; level <= 10; ++level) sum += fisher_info(c, level / 10.0);
  return sum / 11;
}

// The best an allocation of runs can do for d50, as a share of the grid's interval width: an
// interval's width goes as 1 / sqrt(the runs' total information), so no choice of difficulties in
// [0, 1] narrows the grid's 11 levels below sqrt(mean of I over the levels / max of I) (an unknown
// slope only widens both)
double best_width_share(const Curve& c) {
  double best = 0;
  for (int k = 0; k <= 1000; ++k) best = std::max(best, fisher_info(c, k / 1000.0));
  return std::sqrt(grid_info(c) / best);
}

// The same bound when every run serves all designs (one difficulty for all, as the pairing
// asks): the share of runs w_i at d_i = i / 100 that maximises sum_k log I_k(w), the large-sample form
// of the summed-entropy criterion (a D-optimal design), by the multiplicative algorithm
// w_i <- w_i mean_k(I_k(d_i) / I_k(w)); each design's share of the grid's width is
// sqrt(its grid information / I_k(w))
std::vector<double> best_paired_width_shares(const Designs& designs) {
  const std::size_t n = 101, nk = designs.size();
  std::vector<std::vector<double>> rel(nk, std::vector<double>(n));  // I_k(d_i) / grid information
  for (std::size_t k = 0; k < nk; ++k) {
    const double grid = grid_info(designs[k]);
    for (std::size_t i = 0; i < n; ++i) rel[k][i] = fisher_info(designs[k], i / 100.0) / grid;
  }
  std::vector<double> w(n, 1.0 / n), total(nk);
  for (int iteration = 0; iteration <= 3000; ++iteration) {
    for (std::size_t k = 0; k < nk; ++k) {
      total[k] = 0;
      for (std::size_t i = 0; i < n; ++i) total[k] += w[i] * rel[k][i];
    }
    for (std::size_t i = 0; i < n; ++i) {
      double gain = 0;
      for (std::size_t k = 0; k < nk; ++k) gain += rel[k][i] / total[k];
      w[i] *= gain / static_cast<double>(nk);
    }
  }
  std::vector<double> share;
  for (double t : total) share.push_back(1 / std::sqrt(t));
  return share;
}

}  // namespace

TEST_CASE("psi: the posterior equals a brute-force likelihood on the grid", "[eval][psi]") {
  PsiParams p;
  p.d50_points = 11, p.slope_points = 3, p.lapse_points = 2;
  const PsiGrid g(p);
  const std::vector<DoseLevel> lv = {{0.2, 5, 0}, {0.5, 6, 3}, {0.8, 4, 4}};
  const std::vector<double> post = psi_posterior(g, lv);
  std::vector<double> brute;
  for (double d50 : g.d50_values())
    for (double s : g.slope_values())
      for (double lapse : g.lapse_values()) {
        const Curve c{d50, s, lapse};
        double l = 1;
        for (const DoseLevel& x : lv) l *= std::pow(c.p(x.d), x.k) * std::pow(1 - c.p(x.d), x.n - x.k);
        brute.push_back(l);
      }
  double z = 0;
  for (double v : brute) z += v;
  REQUIRE(post.size() == brute.size());
  for (std::size_t t = 0; t < post.size(); ++t) CHECK(post[t] == Approx(brute[t] / z).margin(1e-12));
}

TEST_CASE("psi: the summaries of a posterior concentrated on one grid point", "[eval][psi]") {
  const PsiGrid g;
  std::vector<double> post(g.size(), 0.0);
  const std::size_t i = 60, j = 8, l = 2;  // d50 0.5, slope 16, lapse 0.05
  post[g.index(i, j, l)] = 1;
  const PsiSummary s = summarize_posterior(g, post);
  const double h = g.d50_values()[1] - g.d50_values()[0];
  CHECK(s.d50 == Approx(0.5));
  CHECK(s.d50_low == Approx(0.5 - 0.5 * h + 0.025 * h));
  CHECK(s.d50_high == Approx(0.5 - 0.5 * h + 0.975 * h));
  CHECK(s.slope == Approx(16));
  CHECK(s.lapse == Approx(0.05));
  // at the edge of the grid the interval is open
  std::fill(post.begin(), post.end(), 0.0);
  post[g.index(0, j, l)] = 1;
  CHECK(std::isnan(summarize_posterior(g, post).d50_low));
}

TEST_CASE("psi: the choice picks where the outcome is uncertain, and is a function of its inputs", "[eval][psi]") {
  const PsiGrid g;
  // a design known to have d50 near 0.3: the next difficulty is near it, not at an end
  std::mt19937_64 rng(7);
  std::vector<Trial> t;
  for (int k = 0; k < 40; ++k) {
    const double d = (k % 11) / 10.0;
    t.push_back({d, uniform01(rng) < Curve{0.3, 20, 0}.p(d)});
  }
  const std::vector<double> post = psi_posterior(g, aggregate_levels(t));
  const std::vector<double> d = psi_choose(g, {post}, 3);
  REQUIRE(d.size() == 3);
  for (double x : d) CHECK(std::abs(x - 0.3) < 0.25);
  CHECK(psi_choose(g, {post}, 3) == d);
  // the chosen candidate has the least expected entropy of all
  double best = 1e300;
  for (std::size_t c = 0; c < g.candidates().size(); ++c) best = std::min(best, psi_expected_entropy(g, post, c));
  const auto first = static_cast<std::size_t>(std::lround(d[0] * 20));
  CHECK(psi_expected_entropy(g, post, first) == best);
}

namespace {

// the adaptive median width as a share of the grid logistic's (a missing interval counted as wider
// than any) and of the grid posterior's: the bounds a study must meet
struct WidthShares {
  double logistic_low, logistic_high, posterior_high;
};

// both samplers cover the true d50 in 90 % of the cells, the adaptive one not always (an interval
// that always covers is too wide), every adaptive cell has a d50, and the widths are within `w`
void check_study(const Study& st, const WidthShares& w) {
  const SamplerResult &fixed = st.fixed, &fixed_psi = st.fixed_psi, &adaptive = st.adaptive;
  const double wf = median(fixed.widths), wfp = median(fixed_psi.widths), wa = median(adaptive.widths);
  INFO("grid, logistic: " << fixed.covered << "/" << fixed.rows << " covered, " << fixed.with_d50 << " with a d50, "
                          << fixed.closed << " closed intervals, median width " << wf);
  INFO("grid, posterior: " << fixed_psi.covered << "/" << fixed_psi.rows << " covered, median width " << wfp);
  INFO("adaptive: " << adaptive.covered << "/" << adaptive.rows << " covered, " << adaptive.closed
                    << " closed, median width " << wa);
  // the grid's logistic fit has no d50 where its data are degenerate (separation, too few falls);
  // where it has one, its interval covers
  CHECK(fixed.covered >= 0.9 * fixed.with_d50);
  CHECK(fixed_psi.covered >= 0.9 * fixed_psi.rows);
  CHECK(adaptive.covered >= 0.9 * adaptive.rows);
  CHECK(adaptive.covered <= 0.99 * adaptive.rows);
  CHECK(adaptive.with_d50 == adaptive.rows);
  CHECK(wa >= w.logistic_low * wf);
  CHECK(wa <= w.logistic_high * wf);
  CHECK(wa <= w.posterior_high * wfp);
}

}  // namespace

TEST_CASE("psi: both samplers' 95 % intervals cover the true d50 in at least 90 % of 200 seeds", "[eval][psi]") {
  const Study st = study(kSteep, 200, true);
  CHECK(st.adaptive.closed == st.adaptive.rows);
  // on steep boundaries the adaptive interval is narrower at equal runs: measured 0.54 x the grid's
  // logistic interval and 0.72 x the grid posterior's (docs/evaluation.md)
  check_study(st, {0.0, 0.6, 0.8});
  // the information allows halving (the best allocation: 0.36-0.37 x the grid's), and each design
  // alone on its own terrains gets it (measured 0.47 x): the rest is the price of pairing, one
  // difficulty for three designs whose boundaries lie 0.12-0.15 apart
  for (const Curve& c : kSteep) CHECK(best_width_share(c) < 0.4);
  const double wf = median(st.fixed.widths), wu = median(st.unpaired.widths);
  INFO("unpaired adaptive: " << st.unpaired.covered << "/" << st.unpaired.rows << " covered, median width " << wu
                             << " (" << wu / wf << " x the grid's logistic), per design "
                             << design_medians(st.unpaired, 3) << "; paired " << design_medians(st.adaptive, 3));
  CHECK(st.unpaired.covered >= 0.9 * st.unpaired.rows);
  CHECK(wu <= 0.5 * wf);
  // paired, even the best allocation (curve known, large samples) leaves every design above half
  // the grid's width: 0.61, 0.58 and 0.59 x. The measured 0.54 x beats it only because the grid's
  // logistic fit at 40 runs is wider than its large-sample width (and has no interval in a quarter
  // of the cells)
  const std::vector<double> paired = best_paired_width_shares(kSteep);
  INFO("best paired width shares " << paired[0] << ", " << paired[1] << ", " << paired[2]);
  for (double share : paired) CHECK(share > 0.55);
  // with the three boundaries at one d50 the pairing costs nothing: the bound is the lone design's
  const Curve one = kSteep[1];
  for (double share : best_paired_width_shares({one, one, one})) CHECK(share == Approx(best_width_share(one)).epsilon(0.02));
}

TEST_CASE("psi: on shallow boundaries both samplers cover in at least 90 % of 200 seeds, at about the same width",
          "[eval][psi]") {
  // a shallow curve spreads its information over the whole range, where the grid's levels already
  // are: the adaptive interval is no wider than the grid posterior's, and far from half the grid's
  const Study st = study(kShallow, 200, true);
  check_study(st, {0.75, 10.0, 1.0});
  // each design alone on its own terrains is no narrower than 3/4 of the grid's (measured 0.95 x)
  const double wf = median(st.fixed.widths), wu = median(st.unpaired.widths);
  INFO("unpaired adaptive: median width " << wu << " (" << wu / wf << " x the grid's logistic), per design "
                                          << design_medians(st.unpaired, 3));
  CHECK(wu >= 0.75 * wf);
  // no sampler could halve it: the best allocation of the runs, curve known, narrows the grid's
  // interval to 0.90, 0.73 and 0.52 x for slopes 3, 6 and 12 (median 0.73)
  std::vector<double> share;
  for (const Curve& c : kShallow) share.push_back(best_width_share(c));
  INFO("best width shares " << share[0] << ", " << share[1] << ", " << share[2]);
  CHECK(median(share) > 0.7);
  CHECK(share[0] > 0.85);
}

TEST_CASE("psi: P(d50_b > d50_a) of two posteriors", "[eval][psi]") {
  const PsiGrid g;
  std::vector<double> a(g.size(), 0.0), b(g.size(), 0.0);
  a[g.index(40, 3, 1)] = 1, b[g.index(60, 8, 0)] = 1;
  CHECK(psi_prob_greater(g, a, b) == Approx(1.0));
  CHECK(psi_prob_greater(g, b, a) == Approx(0.0));
  CHECK(psi_prob_greater(g, a, a) == Approx(0.5));
  // a spread over two d50 values, b at one of them: half of a below, half tied
  a[g.index(40, 3, 1)] = 0.5, a[g.index(60, 2, 4)] = 0.5;
  CHECK(psi_prob_greater(g, a, b) == Approx(0.75));
  const std::vector<double> m = psi_d50_marginal(g, a);
  CHECK(m[40] == Approx(0.5));
  CHECK(m[60] == Approx(0.5));
}

namespace {

// the share of `seeds` seeds in which the 95 % credible interval of d50_1 - d50_0 excludes 0, for
// designs 0 and 1 on the same 40 terrains of the grid or the adaptive sampler (equal runs, so equal
// simulation CPU; the choice adds under 1 %)
std::pair<double, double> shift_power(const Designs& designs, int seeds) {
  const PsiGrid grid;
  int grid_hits = 0, adaptive_hits = 0;
  auto differs = [&](const std::vector<std::vector<Trial>>& t) {
    const double p = psi_prob_greater(grid, psi_posterior(grid, aggregate_levels(t[0])),
                                      psi_posterior(grid, aggregate_levels(t[1])));
    return p >= 0.975 || p <= 0.025;
  };
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937_64 g(9000 + seed);
    grid_hits += differs(draw(designs, grid_levels(40), g));
    adaptive_hits += differs(adaptive_trials(grid, designs, 40, 4, g));
  }
  return {static_cast<double>(grid_hits) / seeds, static_cast<double>(adaptive_hits) / seeds};
}

}  // namespace

TEST_CASE("psi: power per CPU second at a known d50 shift: adaptive on steep boundaries, even on shallow ones",
          "[eval][psi]") {
  const auto [steep_grid, steep_adaptive] = shift_power({{0.5, 25, 0.04}, {0.6, 25, 0.04}}, 100);
  INFO("shift 0.1, slope 25: grid " << steep_grid << ", adaptive " << steep_adaptive);
  CHECK(steep_grid < 0.7);
  CHECK(steep_adaptive >= 0.85);
  const auto [shallow_grid, shallow_adaptive] = shift_power({{0.5, 6, 0.04}, {0.65, 6, 0.04}}, 100);
  INFO("shift 0.15, slope 6: grid " << shallow_grid << ", adaptive " << shallow_adaptive);
  CHECK(std::abs(shallow_adaptive - shallow_grid) < 0.15);
}
