// regression_adaptive_test.cpp: compare of batches whose terrains differ — the terrains both ran
// alike, and the unpaired d50 verdict from the two posteriors with Holm across the batch's rows.
#include <catch2/catch.hpp>

#include <cmath>

#include "eval/regression_adaptive.h"
#include "tests/eval/synthetic.h"
#include "util/rng.h"

using namespace hop;
using synth::run_row;

namespace {

// `terrains` hills terrains for feet A and B: terrain t at difficulty offset + 0.09 (t mod 11); foot A falls with a logistic of d50 `d50_a` (slope 15), B of 0.5; seeded draws
std::vector<RunRow> batch(double d50_a, double offset, std::uint64_t seed, int terrains = 110) {
  SplitMix64 rng(seed);
  std::vector<RunRow> runs;
  for (int t = 0; t < terrains; ++t) {
    const double d = offset + 0.09 * (t % 11);
    for (const char* foot : {"A", "B"}) {
      const double d50 = foot[0] == 'A' ? d50_a : 0.5;
      const bool fell = rng.chance(1 / (1 + std::exp(-15 * (d - d50))));
      RunRow r = run_row(t, "hills", foot, "base", fell ? "fell" : "completed");
      r.difficulty = d;
      runs.push_back(r);
    }
  }
  return runs;
}

const BoundaryRegressionRow& row_of(const BoundaryRegressionReport& rep, const std::string& foot) {
  for (const BoundaryRegressionRow& r : rep.rows)
    if (r.foot == foot) return r;
  FAIL("no row of foot " << foot);
  return rep.rows.front();
}

}  // namespace

TEST_CASE("regression_adaptive: terrains agree where class and difficulty agree in both batches",
          "[eval][regression]") {
  const std::vector<RunRow> a = batch(0.6, 0.0, 1, 22), b = batch(0.6, 0.0, 2, 22);
  CHECK(agreeing_terrains(a, b).size() == 22);
  std::vector<RunRow> moved = b;
  moved[2 * 5].difficulty += 0.05;  // terrain 5 of foot A only: the whole terrain stops agreeing
  moved[2 * 7 + 1].terrain_class = "rough";
  const std::set<int> agree = agreeing_terrains(a, moved);
  CHECK(agree.size() == 20);
  CHECK_FALSE(agree.count(5));
  CHECK_FALSE(agree.count(7));
  CHECK(runs_on_terrains(a, agree).size() == 40);
  std::vector<RunRow> other = b;
  other[0].variant = "k05";
  CHECK_THROWS_AS(agreeing_terrains(a, other), NotComparable);
}

TEST_CASE("regression_adaptive: an unpaired d50 drop is flagged, the same curve is not", "[eval][regression]") {
  // the candidate's terrains are all at other difficulties (offset 0.05): nothing pairs
  const std::vector<RunRow> base = batch(0.6, 0.0, 11);
  const std::vector<RunRow> easier = batch(0.4, 0.05, 12), same = batch(0.6, 0.05, 13);
  const std::set<int> none = agreeing_terrains(base, easier);
  CHECK(none.empty());
  const BoundaryRegressionReport rep = compare_boundaries_unpaired(base, easier, none, 0.05, 0.05);
  REQUIRE(rep.rows.size() == 2);
  CHECK(rep.regression);
  const BoundaryRegressionRow& a = row_of(rep, "A");
  CHECK(a.verdict == "regression");
  CHECK(a.note == "unpaired");
  CHECK(a.pairs == 0);
  CHECK(a.diff == Approx(-0.2).margin(0.06));
  CHECK(a.diff_low < a.diff);
  CHECK(a.diff < a.diff_high);
  CHECK(a.diff_high < 0);
  CHECK(a.p_holm < 0.05);
  const BoundaryRegressionRow& b = row_of(rep, "B");  // the same curve in both
  CHECK(b.verdict == "no_difference");
  CHECK(b.diff_low < 0);
  CHECK(b.diff_high > 0);
  // Holm over the class's two rows: the smaller p doubled, the other at least as large
  CHECK(b.p_holm >= a.p_holm);

  const BoundaryRegressionReport rep2 = compare_boundaries_unpaired(base, same, agreeing_terrains(base, same), 0.05, 0.05);
  CHECK_FALSE(rep2.regression);
  for (const BoundaryRegressionRow& r : rep2.rows) CHECK(r.verdict == "no_difference");

  // the rows write and read back (the note token "unpaired" is known to the parser)
  for (const BoundaryRegressionRow& r : rep.rows)
    CHECK(parse_boundary_regression_row(format_csv(r).substr(0, format_csv(r).size() - 1), "t").note == r.note);
}

TEST_CASE("regression_adaptive: Holm spans every row of the batch, across classes", "[eval][regression]") {
  // a batch's verdict is "regression" when any row is, so its rows are one family: the false alarms
  // of a batch stay at alpha however many classes it has. Rough here is a copy of hills (the same
  // outcomes), so each raw tail appears twice: Holm over the four rows gives A 4 p, over the two of
  // hills alone 2 p
  auto with_rough_copy = [](std::vector<RunRow> runs) {
    const std::size_t n = runs.size();
    for (std::size_t i = 0; i < n; ++i) {
      RunRow r = runs[i];
      r.terrain += 1000, r.terrain_class = "rough";
      runs.push_back(r);
    }
    return runs;
  };
  const std::vector<RunRow> base = batch(0.6, 0.0, 41, 44), cand = batch(0.5, 0.0, 42, 44);
  const BoundaryRegressionRow hills = row_of(compare_boundaries_unpaired(base, cand, {}, 0.05, 0.05), "A");
  const BoundaryRegressionReport both =
      compare_boundaries_unpaired(with_rough_copy(base), with_rough_copy(cand), {}, 0.05, 0.05);
  REQUIRE(both.rows.size() == 4);
  INFO("A, hills alone: p_holm " << hills.p_holm);
  REQUIRE(hills.p_holm > 0);
  REQUIRE(hills.p_holm < 0.5);
  for (const BoundaryRegressionRow& r : both.rows)
    if (r.foot == "A") CHECK(r.p_holm == Approx(2 * hills.p_holm));
}

TEST_CASE("regression_adaptive: a side with one difficulty has no d50 and no verdict", "[eval][regression]") {
  std::vector<RunRow> base = batch(0.6, 0.0, 21, 11), cand = batch(0.6, 0.0, 22, 11);
  for (RunRow& r : cand) r.difficulty = 0.5;
  const BoundaryRegressionReport rep = compare_boundaries_unpaired(base, cand, {}, 0.05, 0.05);
  for (const BoundaryRegressionRow& r : rep.rows) {
    CHECK(r.verdict.empty());
    CHECK(r.note == "cand_no_spread;unpaired");
    CHECK(std::isnan(r.p_holm));
  }
  CHECK_FALSE(rep.regression);
}

TEST_CASE("regression_adaptive: compare_runs reads the fall rates and the d50 as each reading of compare does",
          "[eval][regression]") {
  // the candidate's foot A falls 0.3 easier (d50 0.3 against 0.6); `moved` has its terrains 0-54 at
  // other difficulties (0.05 harder), so only 55-109 agree (the logistic reading refuses that)
  const std::vector<RunRow> base = batch(0.6, 0.0, 31), cand = batch(0.3, 0.0, 32);
  std::vector<RunRow> moved = cand;
  for (RunRow& r : moved)
    if (r.terrain < 55) r.difficulty += 0.05;
  auto pairs_of_a = [](const BatchComparison& c) {
    for (const RegressionRow& r : c.rates.rows)
      if (r.foot == "A" && r.terrain_class == "all") return r.pairs;
    return -1;
  };
  const BatchComparison adaptive = compare_runs(base, moved, CompareReading::adaptive, 0.05, 0.02, 0.05);
  const BatchComparison posterior = compare_runs(base, moved, CompareReading::posterior, 0.05, 0.02, 0.05);
  BoundaryParams bp;
  bp.replicates = 200;
  const BatchComparison logistic = compare_runs(base, cand, CompareReading::logistic, 0.05, 0.02, 0.05, bp);
  CHECK(pairs_of_a(adaptive) == 55);   // the agreeing terrains only
  CHECK(pairs_of_a(posterior) == 110);  // the whole terrain set
  CHECK(pairs_of_a(logistic) == 110);
  CHECK_THROWS_AS(compare_runs(base, moved, CompareReading::logistic, 0.05, 0.02, 0.05, bp), NotComparable);
  CHECK(row_of(adaptive.d50, "A").note.find(kUnpairedNote) != std::string::npos);
  CHECK(row_of(posterior.d50, "A").note.find(kUnpairedNote) != std::string::npos);
  CHECK(row_of(logistic.d50, "A").note.find(kUnpairedNote) == std::string::npos);
  for (const BatchComparison* c : {&adaptive, &posterior, &logistic}) {
    CHECK(row_of(c->d50, "A").verdict == "regression");
    CHECK(row_of(c->d50, "B").verdict != "regression");
    CHECK(c->regression() == (c->rates.regression || c->d50.regression));
    CHECK(c->regression());
  }
}
