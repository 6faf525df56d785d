// psi_difference_test.cpp: the difference of two d50 posteriors (psi_difference) and
// boundary_comparisons.csv of a batch read by the posterior (compare_psi_d50): the same d50 as its
// boundaries.csv, an interval that tells separated boundaries from equal ones, the notes of a label
// without a d50, and the logistic reading unchanged.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "eval/psi.h"
#include "eval/summary.h"
#include "tests/eval/synthetic.h"
#include "util/rng.h"

using namespace hop;
using synth::run_row;

namespace {

// `terrains` hills terrains at 11 levels, feet A B C falling by logistics of slope 15 (d50 per foot),
// and one flat terrain at difficulty 0 for each foot; seeded draws
std::vector<RunRow> batch(const std::map<std::string, double>& d50, std::uint64_t seed, int terrains = 66) {
  SplitMix64 rng(seed);
  std::vector<RunRow> runs;
  for (int t = 0; t < terrains; ++t) {
    const double d = 0.1 * (t % 11);
    for (const auto& [foot, x] : d50) {
      const bool fell = rng.chance(1 / (1 + std::exp(-15 * (d - x))));
      RunRow r = run_row(t, "hills", foot, "base", fell ? "fell" : "completed");
      r.difficulty = d;
      runs.push_back(r);
    }
  }
  for (const auto& [foot, x] : d50) {
    RunRow r = run_row(terrains, "flat", foot, "base", "completed");
    r.difficulty = 0;
    runs.push_back(r);
  }
  return runs;
}

const D50ComparisonRow& row_of(const std::vector<D50ComparisonRow>& rows, const std::string& a, const std::string& b,
                               const std::string& cls) {
  for (const D50ComparisonRow& r : rows)
    if (r.a == a && r.b == b && r.terrain_class == cls) return r;
  FAIL("no row " << a << " " << b << " " << cls);
  return rows.front();
}

}  // namespace

TEST_CASE("psi_difference: its tail is psi_prob_greater's two-sided, its interval holds the difference",
          "[eval][psi]") {
  const PsiGrid g;
  const std::vector<RunRow> runs = batch({{"A", 0.3}, {"B", 0.7}}, 5);
  std::map<std::string, std::vector<Trial>> trials;
  for (const RunRow& r : runs)
    if (r.terrain_class == "hills") trials[r.foot].push_back({r.difficulty, is_fall(r)});
  const std::vector<double> a = psi_posterior(g, aggregate_levels(trials["A"]));
  const std::vector<double> b = psi_posterior(g, aggregate_levels(trials["B"]));
  const PsiDifference d = psi_difference(g, psi_d50_marginal(g, a), psi_d50_marginal(g, b));
  const double p = psi_prob_greater(g, a, b);
  CHECK(d.tail == Approx(2 * std::min(p, 1 - p)).margin(1e-12));
  CHECK(d.low > 0.2);  // B's boundary 0.4 above A's: the whole interval above 0
  CHECK(d.high < 0.6);
  // a posterior against itself: symmetric about 0, the tail 1
  const PsiDifference same = psi_difference(g, psi_d50_marginal(g, a), psi_d50_marginal(g, a));
  CHECK(same.low == Approx(-same.high).margin(1e-9));
  CHECK(same.low < 0);
  CHECK(same.tail == Approx(1.0));
}

TEST_CASE("compare_psi_d50: boundary_comparisons by the posterior hold boundaries.csv's d50 of each label",
          "[eval][psi]") {
  const std::vector<RunRow> runs = batch({{"A", 0.3}, {"B", 0.7}, {"C", 0.32}}, 9);
  const std::vector<D50ComparisonRow> rows = compare_psi_d50(runs, PsiGrid{});
  // the same pairs of labels and classes as the logistic reading, in its order
  const std::vector<D50ComparisonRow> logistic = compare_d50(runs);
  REQUIRE(rows.size() == logistic.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CHECK(rows[i].a == logistic[i].a);
    CHECK(rows[i].b == logistic[i].b);
    CHECK(rows[i].terrain_class == logistic[i].terrain_class);
    CHECK(rows[i].terrains == logistic[i].terrains);
    CHECK(rows[i].method == "psi");
    CHECK(logistic[i].method == "logistic");
    CHECK(rows[i].replicates == 0);
  }
  // d50_a, d50_b are the boundaries.csv rows' of the same labels and class, to the bit
  std::map<std::string, double> d50;
  for (const BoundaryRow& b : compute_psi_boundaries(runs, PsiGrid{}))
    if (b.terrain_class == "hills") d50[b.foot] = b.d50;
  const D50ComparisonRow& ab = row_of(rows, "A/base", "B/base", "hills");
  CHECK(ab.d50_a == d50["A"]);
  CHECK(ab.d50_b == d50["B"]);
  CHECK(ab.diff == d50["B"] - d50["A"]);
  CHECK(ab.note == "unpaired");
  CHECK(ab.diff_low > 0);  // separated boundaries: seen
  CHECK(ab.diff_low < ab.diff);
  CHECK(ab.diff < ab.diff_high);
  const D50ComparisonRow& ac = row_of(rows, "A/base", "C/base", "hills");
  CHECK(ac.diff_low < 0);  // 0.02 apart: not told apart
  CHECK(ac.diff_high > 0);
  // flat ground, one difficulty: no d50 on either side, no difference
  const D50ComparisonRow& flat = row_of(rows, "A/base", "B/base", "flat");
  CHECK(flat.note == "a_no_spread;b_no_spread;unpaired");
  CHECK(std::isnan(flat.d50_a));
  CHECK(std::isnan(flat.diff));
  CHECK(std::isnan(flat.diff_low));
  // the CSV row reads back as written, method and notes included
  const std::string line = format_csv(ab);
  CHECK(format_csv(parse_d50_comparison_row(line.substr(0, line.size() - 1), "test")) == line);
  CHECK(format_csv(parse_d50_comparison_row(format_csv(flat).substr(0, format_csv(flat).size() - 1), "t")) ==
        format_csv(flat));
  // the batch's reading: the posterior, or compare_d50 byte for byte
  std::string a, b;
  for (const D50ComparisonRow& r : fitted_d50_comparisons(runs, false)) a += format_csv(r);
  for (const D50ComparisonRow& r : logistic) b += format_csv(r);
  CHECK(a == b);
  CHECK(format_csv(fitted_d50_comparisons(runs, true).front()) == format_csv(rows.front()));
}

TEST_CASE("compare_psi_d50: the same curve is told apart rarely, a shift of 0.2 every time", "[eval][psi]") {
  // as the logistic reading's tests (boundary_test.cpp): two labels on one curve, 20 seeds; a
  // shift of +0.2 on 120 terrains, 5 seeds
  int include_zero = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const D50ComparisonRow r = row_of(compare_psi_d50(batch({{"A", 0.5}, {"B", 0.5}}, seed), PsiGrid{}), "A/base",
                                      "B/base", "hills");
    if (r.diff_low <= 0 && r.diff_high >= 0) ++include_zero;
  }
  CHECK(include_zero >= 18);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    INFO(seed);
    const D50ComparisonRow r = row_of(compare_psi_d50(batch({{"A", 0.4}, {"B", 0.6}}, 100 + seed, 120), PsiGrid{}),
                                      "A/base", "B/base", "hills");
    CHECK(r.diff_low > 0);
  }
}
