// boundary_test.cpp: logistic failure boundaries — the fit against known answers, interval
// coverage, degenerate cases, paired bootstraps, the regression check and the CSV round trips.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "eval/boundary.h"
#include "eval/csv.h"
#include "eval/regression.h"
#include "tests/eval/synthetic.h"
#include "tests/test_util.h"

using namespace hop;

namespace {

// uniform in [0, 1) from the top 53 bits (mt19937_64's output is specified; its distributions are not)
double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

double true_p(double d, double d50, double slope) { return 1 / (1 + std::exp(-slope * (d - d50))); }

// difficulty level of terrain t: 10 levels 0, 1/9, ..., 1
double level(int t) { return (t % 10) / 9.0; }

// falls drawn from a logistic curve on `terrains` terrains of 10 levels
std::vector<Trial> draw_trials(double d50, double slope, int terrains, std::mt19937_64& g) {
  std::vector<Trial> out;
  for (int t = 0; t < terrains; ++t) out.push_back({level(t), uniform01(g) < true_p(level(t), d50, slope)});
  return out;
}

// exact counts: n runs at each d, k of them falls
std::vector<Trial> trials_from_counts(const std::vector<DoseLevel>& counts) {
  std::vector<Trial> out;
  for (const DoseLevel& l : counts)
    for (int i = 0; i < l.n; ++i) out.push_back({l.d, i < l.k});
  return out;
}

// runs of one label on terrains 0..terrains-1 of one class, falls drawn from a logistic curve
std::vector<RunRow> draw_runs(const std::string& foot, const std::string& variant, const std::string& cls,
                              double d50, double slope, int terrains, std::mt19937_64& g, int first = 0) {
  std::vector<RunRow> out;
  for (int t = 0; t < terrains; ++t) {
    const bool fall = uniform01(g) < true_p(level(t), d50, slope);
    RunRow r = synth::run_row(first + t, cls, foot, variant, fall ? "fell" : "completed");
    r.difficulty = level(t);
    out.push_back(r);
  }
  return out;
}

void append(std::vector<RunRow>& to, const std::vector<RunRow>& from) { to.insert(to.end(), from.begin(), from.end()); }

// the test's own log-likelihood of logit p = b0 + b1 d (written independently of boundary.cpp)
double test_loglik(const std::vector<DoseLevel>& lv, double b0, double b1) {
  double ll = 0;
  for (const DoseLevel& l : lv) {
    const double p = 1 / (1 + std::exp(-(b0 + b1 * l.d)));
    ll += l.k * std::log(p) + (l.n - l.k) * std::log(1 - p);
  }
  return ll;
}

// brute force: a grid over (b0, b1), refined around the best point ten times
std::pair<double, double> grid_maximum(const std::vector<DoseLevel>& lv) {
  double c0 = 0, c1 = 0, half = 20;
  for (int round = 0; round < 10; ++round) {
    double best = -1e300, b0 = c0, b1 = c1;
    for (int i = -50; i <= 50; ++i)
      for (int j = -50; j <= 50; ++j) {
        const double x0 = c0 + half * i / 50, x1 = c1 + half * j / 50, ll = test_loglik(lv, x0, x1);
        if (ll > best) best = ll, b0 = x0, b1 = x1;
      }
    c0 = b0, c1 = b1, half /= 5;
  }
  return {c0, c1};
}

// max over s of the log-likelihood of logit p = s (d - theta), by golden-section search on [0, 200]
double test_profile_deviance(const std::vector<DoseLevel>& lv, double max_ll, double theta) {
  auto f = [&](double s) { return test_loglik(lv, -s * theta, s); };
  double lo = 0, hi = 200;
  const double r = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 200; ++k) {
    const double m1 = hi - r * (hi - lo), m2 = lo + r * (hi - lo);
    (f(m1) < f(m2) ? lo : hi) = f(m1) < f(m2) ? m1 : m2;
  }
  return 2 * (max_ll - f(0.5 * (lo + hi)));
}

// Bliss (1935), beetle mortality after 5 h of carbon disulphide: log10 dose, beetles, killed
const std::vector<DoseLevel> kBliss = {{1.6907, 59, 6},  {1.7242, 60, 13}, {1.7552, 62, 18}, {1.7842, 56, 28},
                                       {1.8113, 63, 52}, {1.8369, 59, 53}, {1.8610, 62, 61}, {1.8839, 60, 60}};

const BoundaryRegressionRow& find_row(const BoundaryRegressionReport& rep, const std::string& foot) {
  for (const BoundaryRegressionRow& r : rep.rows)
    if (r.foot == foot) return r;
  FAIL("no row for foot " << foot);
  return rep.rows.front();
}

}  // namespace

TEST_CASE("boundary: IRLS matches a published fit and a brute-force maximum", "[eval][boundary]") {
  // the published logit fit of the beetle data (Dobson & Barnett, Table 7.3): -60.717, 34.270
  LogisticFit f = fit_logistic(kBliss);
  REQUIRE(f.converged);
  CHECK(f.note.empty());
  CHECK(f.b0 == Approx(-60.717).margin(0.001));
  CHECK(f.b1 == Approx(34.270).margin(0.001));
  CHECK(f.d50 == Approx(60.717 / 34.270).margin(1e-4));
  CHECK(f.iterations < 15);

  // a small odd dataset against the test's own grid search
  const std::vector<DoseLevel> small = {{0, 8, 1}, {0.25, 8, 2}, {0.5, 8, 5}, {0.75, 7, 4}, {1, 9, 8}};
  LogisticFit g = fit_logistic(small);
  auto [b0, b1] = grid_maximum(small);
  REQUIRE(g.converged);
  CHECK(g.b0 == Approx(b0).margin(1e-4));
  CHECK(g.b1 == Approx(b1).margin(1e-4));
  CHECK(g.loglik == Approx(test_loglik(small, b0, b1)).epsilon(1e-9));

  // the same data as single runs in a shuffled order aggregate to the same levels and fit
  std::vector<Trial> trials = trials_from_counts(small);
  std::mt19937_64 rng(3);
  std::shuffle(trials.begin(), trials.end(), rng);
  std::vector<DoseLevel> lv = aggregate_levels(trials);
  REQUIRE(lv.size() == 5);
  CHECK(lv[3].d == 0.75);
  CHECK(lv[3].n == 7);
  CHECK(lv[3].k == 4);
  CHECK(fit_logistic(lv).b1 == Approx(g.b1).epsilon(1e-12));
}

TEST_CASE("boundary: a large synthetic sample recovers its curve", "[eval][boundary]") {
  std::mt19937_64 g(11);
  std::vector<Trial> trials = draw_trials(0.4, 8, 20000, g);  // b0 = -3.2, b1 = 8
  LogisticFit f = fit_logistic(aggregate_levels(trials));
  REQUIRE(f.converged);
  CHECK(f.b0 == Approx(-3.2).margin(0.25));
  CHECK(f.b1 == Approx(8).margin(0.5));
  CHECK(f.d50 == Approx(0.4).margin(0.01));
  BoundaryRow row = fit_boundary(trials);
  CHECK(row.runs == 20000);
  CHECK(row.note.empty());
  CHECK(row.d50_low < 0.4);
  CHECK(row.d50_high > 0.4);
  CHECK(row.d50_high - row.d50_low < 0.05);
}

TEST_CASE("boundary: the profile interval ends are where the deviance rises by 3.841", "[eval][boundary]") {
  LogisticFit f = fit_logistic(kBliss);
  D50Interval ci = d50_profile_interval(kBliss, f);
  REQUIRE(std::isfinite(ci.low));
  REQUIRE(std::isfinite(ci.high));
  CHECK(ci.low < f.d50);
  CHECK(ci.high > f.d50);
  // checked with the test's own likelihood and a golden-section maximisation over the slope
  CHECK(test_profile_deviance(kBliss, f.loglik, ci.low) == Approx(3.841459).margin(1e-4));
  CHECK(test_profile_deviance(kBliss, f.loglik, ci.high) == Approx(3.841459).margin(1e-4));
  CHECK(test_profile_deviance(kBliss, f.loglik, f.d50) == Approx(0).margin(1e-6));
  double s = f.b1;
  CHECK(d50_profile_deviance(kBliss, f, f.d50, s) == Approx(0).margin(1e-8));
  CHECK(s == Approx(f.b1).epsilon(1e-8));
}

TEST_CASE("boundary: the profile interval covers the true d50 in at least 90 of 100 trials", "[eval][boundary]") {
  // d50 = 0.55, slope 10, 10 levels x 12 terrains per trial
  int covered = 0, covered_wrong = 0, fitted = 0;
  double widest = 0;
  for (int trial = 0; trial < 100; ++trial) {
    std::mt19937_64 g(1000 + trial);
    BoundaryRow row = fit_boundary(draw_trials(0.55, 10, 120, g));
    if (!std::isfinite(row.d50_low) || !std::isfinite(row.d50_high)) continue;
    ++fitted;
    covered += row.d50_low <= 0.55 && 0.55 <= row.d50_high;
    covered_wrong += row.d50_low <= 0.70 && 0.70 <= row.d50_high;  // a wrong boundary
    widest = std::max(widest, row.d50_high - row.d50_low);
  }
  INFO("fitted " << fitted << ", covered " << covered << ", wrong value covered " << covered_wrong
                 << ", widest " << widest);
  CHECK(fitted == 100);            // 120 runs of this curve are never degenerate in these seeds
  CHECK(covered >= 90);
  CHECK(covered <= 99);            // a 95 % interval that always covers would be too wide
  CHECK(covered_wrong <= 20);
  CHECK(widest < 0.5);
}

TEST_CASE("boundary: degenerate data give an empty d50 and a note", "[eval][boundary]") {
  auto fit = [](const std::vector<DoseLevel>& counts) { return fit_boundary(trials_from_counts(counts)); };
  auto check_empty = [](const BoundaryRow& r, const std::string& note) {
    INFO(note);
    CHECK(r.note == note);
    CHECK(std::isnan(r.d50));
    CHECK(std::isnan(r.d50_low));
    CHECK(std::isnan(r.d50_high));
  };
  check_empty(fit({{0, 10, 0}, {0.5, 10, 0}, {1, 10, 0}}), "no_falls");
  check_empty(fit({{0, 10, 10}, {0.5, 10, 10}, {1, 10, 10}}), "all_falls");
  check_empty(fit({{0, 10, 0}, {0.5, 10, 0}, {0.6, 10, 10}, {1, 10, 10}}), "separation");      // complete
  check_empty(fit({{0, 10, 0}, {0.5, 10, 4}, {1, 10, 10}}), "separation");                     // quasi-complete
  check_empty(fit({{0, 10, 10}, {0.5, 10, 3}, {1, 10, 0}}), "separation");                     // falling
  check_empty(fit({{0.5, 20, 7}}), "no_spread");
  check_empty(fit({{0, 3, 1}, {0.5, 3, 2}, {1, 3, 1}}), "too_few_runs");
  check_empty(fit_boundary({}), "too_few_runs");
  check_empty(fit_boundary(std::vector<Trial>(20, Trial{NAN, true})), "unknown_difficulty");
  BoundaryRow down = fit({{0, 10, 6}, {0.5, 10, 5}, {1, 10, 3}});
  check_empty(down, "not_increasing");
  CHECK(down.slope < 0);  // the fitted slope is still reported

  // almost separated (one run out of order) is fitted
  BoundaryRow almost = fit({{0, 10, 0}, {0.5, 10, 1}, {0.6, 10, 10}, {1, 10, 9}});
  CHECK(almost.note.empty());
  CHECK(almost.d50 > 0.5);
  CHECK(almost.d50 < 0.6);
}

TEST_CASE("boundary: a d50 outside [0, 1] and open interval ends are reported with notes", "[eval][boundary]") {
  // falls rising slowly: d50 near 1.3, beyond the terrains
  std::vector<DoseLevel> counts;
  for (int j = 0; j < 10; ++j) {
    const double d = j / 9.0;
    counts.push_back({d, 200, std::round(200 * true_p(d, 1.3, 4))});
  }
  BoundaryRow far = fit_boundary(trials_from_counts(counts));
  CHECK(far.d50 == Approx(1.3).margin(0.05));
  CHECK(far.note.find("outside_range") == 0);
  CHECK(far.d50_low < 1.3);

  // a weak trend: the profile never rises by 3.841 within [-1, 2]
  BoundaryRow flat = fit_boundary(trials_from_counts({{0, 10, 4}, {0.5, 10, 5}, {1, 10, 6}}));
  CHECK(flat.d50 == Approx(0.5).margin(1e-6));
  CHECK(flat.slope > 0);
  CHECK(std::isnan(flat.d50_low));
  CHECK(std::isnan(flat.d50_high));
  CHECK(flat.note == "open_interval");

  // a narrower search range opens an end that the default range closes
  std::mt19937_64 g(5);
  std::vector<Trial> trials = draw_trials(0.55, 10, 120, g);
  BoundaryParams narrow;
  narrow.search_low = 0.53;
  BoundaryRow def = fit_boundary(trials), cut = fit_boundary(trials, narrow);
  CHECK(def.note.empty());
  CHECK(std::isfinite(def.d50_low));
  CHECK(std::isnan(cut.d50_low));
  CHECK(cut.d50_high == Approx(def.d50_high).margin(1e-6));
  CHECK(cut.note == "open_interval");
}

TEST_CASE("boundary: compute_boundaries groups, skips and orders", "[eval][boundary]") {
  std::mt19937_64 g(21);
  std::vector<RunRow> runs;
  append(runs, draw_runs("B", "base", "steps", 0.5, 10, 120, g, 0));
  append(runs, draw_runs("A", "base", "steps", 0.4, 10, 120, g, 0));
  append(runs, draw_runs("A", "base", "hills", 0.6, 10, 120, g, 200));
  // a file terrain and a class without difficulties have no boundary
  std::vector<RunRow> file = draw_runs("A", "base", "file", 0.5, 10, 20, g, 400);
  for (RunRow& r : file) r.difficulty = NAN;
  append(runs, file);
  std::vector<RunRow> nodiff = draw_runs("A", "base", "rough", 0.5, 10, 20, g, 500);
  for (RunRow& r : nodiff) r.difficulty = NAN;
  append(runs, nodiff);
  // sim_error runs and runs without a difficulty are left out of the fit
  runs.push_back(synth::run_row(900, "steps", "A", "base", "sim_error"));
  runs.back().difficulty = 0.5;
  runs.push_back(synth::run_row(901, "steps", "A", "base", "fell"));
  runs.back().difficulty = NAN;

  std::vector<BoundaryRow> rows = compute_boundaries(runs);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].foot == "A");
  CHECK(rows[0].terrain_class == "hills");
  CHECK(rows[1].foot == "A");
  CHECK(rows[1].terrain_class == "steps");
  CHECK(rows[2].foot == "B");
  CHECK(rows[1].runs == 120);
  CHECK(rows[1].d50 == Approx(0.4).margin(0.1));
  CHECK(rows[0].d50 == Approx(0.6).margin(0.1));
  for (const BoundaryRow& r : rows) CHECK(r.d50_low < r.d50);
}

TEST_CASE("boundary: the paired bootstrap is deterministic and independent of the run order", "[eval][boundary]") {
  std::mt19937_64 g(31);
  std::vector<RunRow> runs;
  append(runs, draw_runs("A", "base", "steps", 0.5, 10, 120, g));
  append(runs, draw_runs("B", "base", "steps", 0.6, 10, 120, g));
  auto text = [](const std::vector<D50ComparisonRow>& rows) {
    std::string s;
    for (const D50ComparisonRow& r : rows) s += format_csv(r);
    return s;
  };
  const std::string once = text(compare_d50(runs));
  CHECK(once == text(compare_d50(runs)));
  std::vector<RunRow> shuffled = runs;
  std::mt19937_64 rng(4);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  CHECK(once == text(compare_d50(shuffled)));
  // another seed gives another interval, the same point estimate
  BoundaryParams other;
  other.seed = 99;
  std::vector<D50ComparisonRow> a = compare_d50(runs), b = compare_d50(runs, other);
  REQUIRE(a.size() == 1);
  CHECK(a[0].diff == b[0].diff);
  CHECK(a[0].diff_low != b[0].diff_low);
  CHECK(a[0].replicates >= 950);
  // a run listed twice is an error
  runs.push_back(runs.front());
  CHECK_THROWS_AS(compare_d50(runs), std::invalid_argument);
}

TEST_CASE("boundary: the paired bootstrap detects a shift of +0.2 and not a null difference", "[eval][boundary]") {
  for (int seed = 0; seed < 5; ++seed) {
    std::mt19937_64 g(100 + seed);
    std::vector<RunRow> runs;
    append(runs, draw_runs("A", "base", "steps", 0.45, 10, 120, g));
    append(runs, draw_runs("B", "base", "steps", 0.65, 10, 120, g));
    std::vector<D50ComparisonRow> rows = compare_d50(runs);
    REQUIRE(rows.size() == 1);
    INFO("seed " << seed << ": " << format_csv(rows[0]));
    CHECK(rows[0].a == "A/base");
    CHECK(rows[0].terrains == 120);
    CHECK(rows[0].diff == Approx(0.2).margin(0.1));
    CHECK(rows[0].diff_low > 0);
    CHECK(rows[0].note.empty());
  }
  int includes_zero = 0;
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937_64 g(200 + seed);
    std::vector<RunRow> runs;
    append(runs, draw_runs("A", "base", "steps", 0.55, 10, 120, g));
    append(runs, draw_runs("B", "base", "steps", 0.55, 10, 120, g));
    std::vector<D50ComparisonRow> rows = compare_d50(runs);
    REQUIRE(rows.size() == 1);
    includes_zero += rows[0].diff_low <= 0 && 0 <= rows[0].diff_high;
  }
  CHECK(includes_zero >= 17);
}

TEST_CASE("boundary: comparisons pair feet within a variant and variants within a foot", "[eval][boundary]") {
  std::mt19937_64 g(41);
  std::vector<RunRow> runs;
  for (const char* foot : {"A", "B"})
    for (const char* variant : {"base", "soft"}) append(runs, draw_runs(foot, variant, "steps", 0.5, 10, 60, g));
  BoundaryParams p;
  p.replicates = 50;
  std::vector<D50ComparisonRow> rows = compare_d50(runs, p);
  std::vector<std::string> pairs;
  for (const D50ComparisonRow& r : rows) pairs.push_back(r.a + " " + r.b);
  CHECK(pairs == std::vector<std::string>{"A/base A/soft", "A/base B/base", "A/soft B/soft", "B/base B/soft"});

  // a degenerate side gives no difference and says which side
  std::vector<RunRow> safe;
  append(safe, draw_runs("A", "base", "steps", 0.5, 10, 60, g));
  for (RunRow r : draw_runs("B", "base", "steps", 0.5, 10, 60, g)) {
    r.outcome = Outcome::completed;
    safe.push_back(r);
  }
  std::vector<D50ComparisonRow> one = compare_d50(safe, p);
  REQUIRE(one.size() == 1);
  CHECK(one[0].note == "b_no_falls");
  CHECK(std::isnan(one[0].diff));
  CHECK(std::isnan(one[0].diff_low));
  CHECK(one[0].replicates == 0);

  // nearly separated data: the replicates that miss the one out-of-order run are separated
  std::vector<RunRow> edge;
  for (int t = 0; t < 100; ++t) {
    const double d = t / 99.0;
    RunRow a = synth::run_row(t, "steps", "A", "base", (d > 0.5) != (t == 99) ? "fell" : "completed");
    RunRow b = synth::run_row(t, "steps", "B", "base", (t * 7) % 10 < 10 * d ? "fell" : "completed");
    a.difficulty = b.difficulty = d;
    edge.push_back(a);
    edge.push_back(b);
  }
  std::vector<D50ComparisonRow> e = compare_d50(edge, p);
  REQUIRE(e.size() == 1);
  CHECK(std::isfinite(e[0].diff));
  CHECK(e[0].note == "bootstrap_degenerate");
  CHECK(std::isnan(e[0].diff_low));
  CHECK(e[0].replicates < 48);
}

TEST_CASE("boundary: compare_boundaries flags a shifted candidate and not an identical one", "[eval][boundary]") {
  std::mt19937_64 g(51);
  std::vector<RunRow> base, worse, better;
  append(base, draw_runs("A", "base", "steps", 0.55, 10, 120, g));
  append(base, draw_runs("B", "base", "steps", 0.55, 10, 120, g));
  append(worse, draw_runs("A", "base", "steps", 0.35, 10, 120, g));  // falls on easier terrain
  append(worse, draw_runs("B", "base", "steps", 0.55, 10, 120, g));
  append(better, draw_runs("A", "base", "steps", 0.75, 10, 120, g));
  append(better, draw_runs("B", "base", "steps", 0.55, 10, 120, g));

  BoundaryRegressionReport rep = compare_boundaries(base, worse, 0.05);
  CHECK(rep.regression);
  REQUIRE(rep.rows.size() == 2);
  const BoundaryRegressionRow& a = find_row(rep, "A");
  CHECK(a.pairs == 120);
  CHECK(a.verdict == "regression");
  CHECK(a.diff == Approx(-0.2).margin(0.1));
  CHECK(a.diff_high < 0);
  CHECK(find_row(rep, "B").verdict != "regression");
  const std::string table = format_boundary_regression_table(rep);
  CHECK(table.find("A/base") != std::string::npos);
  CHECK(table.substr(table.size() - 15) == "d50 REGRESSION\n");

  BoundaryRegressionReport same = compare_boundaries(base, base, 0.05);
  CHECK_FALSE(same.regression);
  for (const BoundaryRegressionRow& r : same.rows) {
    CHECK(r.verdict == "no_difference");
    CHECK(r.diff == 0);
    CHECK(r.diff_low == 0);
    CHECK(r.diff_high == 0);
  }
  CHECK(format_boundary_regression_table(same).find("no d50 regression\n") != std::string::npos);

  BoundaryRegressionReport up = compare_boundaries(base, better, 0.05);
  CHECK_FALSE(up.regression);
  CHECK(find_row(up, "A").verdict == "improvement");
  // a shift below the margin is no regression however sure
  CHECK(find_row(compare_boundaries(base, worse, 0.5), "A").verdict == "no_difference");
  // a shift beyond the margin (here 0) whose interval reaches 0 is no regression either: one more
  // fall on one terrain, which a replicate leaves out about a third of the time (difference exactly 0)
  std::vector<RunRow> one_more = base;
  for (RunRow& r : one_more)
    if (r.foot == "A" && r.outcome == Outcome::completed && r.difficulty > 0.5) {
      r.outcome = Outcome::fell;
      break;
    }
  const BoundaryRegressionRow& noisy = find_row(compare_boundaries(base, one_more, 0.0), "A");
  CHECK(noisy.diff < 0);
  CHECK(noisy.diff_high == 0);
  CHECK(noisy.verdict == "no_difference");
}

TEST_CASE("boundary: compare_boundaries refuses batches of different terrains", "[eval][boundary]") {
  std::mt19937_64 g(61);
  std::vector<RunRow> base = draw_runs("A", "base", "steps", 0.55, 10, 50, g);
  std::vector<RunRow> fewer(base.begin(), base.end() - 1);
  CHECK_THROWS_AS(compare_boundaries(base, fewer, 0.05), NotComparable);
  CHECK_THROWS_AS(compare_boundaries(fewer, base, 0.05), NotComparable);
  std::vector<RunRow> moved = base;
  moved[3].terrain = 1000;
  CHECK_THROWS_AS(compare_boundaries(base, moved, 0.05), NotComparable);
  std::vector<RunRow> reclassed = base;
  reclassed[3].terrain_class = "hills";
  CHECK_THROWS_AS(compare_boundaries(base, reclassed, 0.05), NotComparable);
  std::vector<RunRow> harder = base;
  harder[3].difficulty += 0.1;
  CHECK_THROWS_AS(compare_boundaries(base, harder, 0.05), NotComparable);
  std::vector<RunRow> twice = base;
  twice.push_back(base[0]);
  CHECK_THROWS_AS(compare_boundaries(twice, twice, 0.05), NotComparable);
  CHECK_NOTHROW(compare_boundaries(base, base, 0.05));
}

TEST_CASE("boundary: CSV round trips of boundaries, comparisons and regressions", "[eval][boundary]") {
  CHECK(boundaries_csv_header() == "foot,variant,terrain_class,runs,falls,d50,d50_low,d50_high,slope,note,lapse,method\n");
  CHECK(boundary_comparisons_csv_header() ==
        "a,b,terrain_class,terrains,d50_a,d50_b,diff,diff_low,diff_high,replicates,note,method\n");
  CHECK(boundary_regression_csv_header() ==
        "foot,variant,terrain_class,pairs,base_d50,cand_d50,diff,diff_low,diff_high,verdict,note,p_holm\n");

  BoundaryRow b{"C", "base", "steps", 120, 47, 0.55123456, 0.5, NAN, 9.87654, "open_interval"};
  CHECK(format_csv(b) == "C,base,steps,120,47,0.5512,0.5000,,9.8765,open_interval,,logistic\n");
  BoundaryRow psi{"C", "base", "hills", 40, 12, 0.5, 0.45, 0.56, 22.6, "", 0.0312, "psi"};
  CHECK(format_csv(psi) == "C,base,hills,40,12,0.5000,0.4500,0.5600,22.6000,,0.0312,psi\n");
  BoundaryRow empty{"C", "base", "hills", 5, 0, NAN, NAN, NAN, NAN, "too_few_runs"};
  BoundaryRow two{"C", "base", "rough", 120, 60, 1.25, 1.1, NAN, 2, "outside_range;open_interval"};
  D50ComparisonRow c{"A/base", "B/base", "steps", 120, 0.45, 0.65, 0.2, 0.1, 0.3, 998, ""};
  D50ComparisonRow cn{"A/base", "B/base", "hills", 0, NAN, NAN, NAN, NAN, NAN, 0, "a_too_few_runs;b_too_few_runs"};
  D50ComparisonRow cp{"A/base", "B/base", "rough", 40, 0.45, 0.65, 0.2, 0.05, 0.36, 0, "unpaired", "psi"};
  CHECK(format_csv(c) == "A/base,B/base,steps,120,0.4500,0.6500,0.2000,0.1000,0.3000,998,,logistic\n");
  CHECK(format_csv(cp) == "A/base,B/base,rough,40,0.4500,0.6500,0.2000,0.0500,0.3600,0,unpaired,psi\n");
  BoundaryRegressionRow r{"A", "base", "steps", 120, 0.55, 0.35, -0.2, -0.3, -0.1, "regression", ""};
  BoundaryRegressionRow rn{"A", "base", "hills", 120, 0.55, NAN, NAN, NAN, NAN, "", "cand_all_falls"};
  BoundaryRegressionRow ru{"A", "base", "rough", 40, 0.55, 0.35, -0.2, -0.31, -0.08, "regression", "unpaired", 0.0012};
  CHECK(format_csv(r) == "A,base,steps,120,0.5500,0.3500,-0.2000,-0.3000,-0.1000,regression,,\n");
  CHECK(format_csv(ru) == "A,base,rough,40,0.5500,0.3500,-0.2000,-0.3100,-0.0800,regression,unpaired,0.001200\n");

  hoptest::TempDir dir;
  auto round_trip = [&](const std::string& name, const std::string& header, const auto& rows, auto parse, auto read) {
    std::string text = header;
    for (const auto& row : rows) {
      CHECK(format_csv(parse(format_csv(row), "x:2")) == format_csv(row));
      text += format_csv(row);
    }
    hoptest::write_text(dir.file(name), text);
    auto back = read(dir.file(name));
    REQUIRE(back.size() == rows.size());
    std::string again = header;
    for (const auto& row : back) again += format_csv(row);
    CHECK(again == text);
  };
  round_trip("boundaries.csv", boundaries_csv_header(), std::vector<BoundaryRow>{b, empty, two, psi}, parse_boundary_row,
             read_boundaries_csv);
  round_trip("boundary_comparisons.csv", boundary_comparisons_csv_header(), std::vector<D50ComparisonRow>{c, cn, cp},
             parse_d50_comparison_row, read_boundary_comparisons_csv);
  round_trip("boundary_regression.csv", boundary_regression_csv_header(), std::vector<BoundaryRegressionRow>{r, rn, ru},
             parse_boundary_regression_row, read_boundary_regression_csv);

  BoundaryRow parsed = parse_boundary_row("C,base,steps,120,47,0.5512,,,9.8765,open_interval,,logistic\n", "x:2");
  CHECK(std::isnan(parsed.d50_low));
  CHECK(parsed.d50 == 0.5512);
  // strict: unknown notes and verdicts, missing columns, bad headers
  CHECK_THROWS_AS(parse_boundary_row("C,base,steps,120,47,0.5,,,1,made_up,,logistic\n", "x:2"), CsvError);
  CHECK_THROWS_AS(parse_boundary_row("C,base,steps,120,47,0.5,,,1,a_no_falls,,logistic\n", "x:2"), CsvError);
  CHECK_THROWS_AS(parse_boundary_row("C,base,steps,120,47,0.5,,,1,,\n", "x:2"), CsvError);
  CHECK_THROWS_AS(parse_boundary_row("C,base,steps,120,47,0.5,,,1,,,bayes\n", "x:2"), CsvError);  // unknown method
  CHECK_THROWS_AS(parse_d50_comparison_row("A/base,B/base,steps,1,,,,,,0,no_falls\n", "x:2"), CsvError);
  CHECK_THROWS_AS(parse_boundary_row("C,base,steps,10,11,0.5,,,1,,,logistic\n", "x:2"), CsvError);        // falls > runs
  CHECK_THROWS_AS(parse_boundary_row("C,base,steps,10,-1,0.5,,,1,,,logistic\n", "x:2"), CsvError);        // negative
  CHECK_THROWS_AS(parse_boundary_row("C,base,steps,10,5,0.5,0.6,0.7,1,,,logistic\n", "x:2"), CsvError);   // low > d50
  CHECK_THROWS_AS(parse_d50_comparison_row("A/base,B/base,steps,1,,,,0.2,0.1,5,\n", "x:2"), CsvError);
  CHECK_THROWS_AS(parse_boundary_regression_row("A,base,steps,1,,,,,,worse,\n", "x:2"), CsvError);
  hoptest::write_text(dir.file("bad.csv"), "foot,variant\n");
  CHECK_THROWS_AS(read_boundaries_csv(dir.file("bad.csv")), CsvError);
  hoptest::write_text(dir.file("open.csv"), boundaries_csv_header() + "C,base,steps,120,47,0.5,,,1,");
  CHECK_THROWS_AS(read_boundaries_csv(dir.file("open.csv")), CsvError);
}

TEST_CASE("boundary: with many variants, each foot's variants are compared with the reference only",
          "[eval][boundary]") {
  std::vector<hop::RunRow> runs;
  const int variants = 40;  // 40 labels > kAllPairsMaxLabels
  for (int t = 0; t < 12; ++t)
    for (int v = 0; v < variants; ++v) {
      hop::RunRow r;
      r.terrain = t, r.terrain_class = "hills", r.foot = "B";
      r.variant = v == 0 ? "ref" : "v" + std::to_string(v);
      r.difficulty = (t % 6) / 5.0;
      r.outcome = (t % 6) >= 3 ? hop::Outcome::fell : hop::Outcome::completed;
      runs.push_back(r);
    }
  hop::BoundaryParams p;
  p.replicates = 20;
  std::vector<hop::D50ComparisonRow> rows = hop::compare_d50(runs, p);
  CHECK(rows.size() == static_cast<std::size_t>(variants - 1));  // linear, not 40 * 39 / 2
  for (const hop::D50ComparisonRow& r : rows) CHECK((r.a == "B/ref" || r.b == "B/ref"));
}
