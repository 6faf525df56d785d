// regression_test.cpp: compare_batches on a constructed regression and non-comparable pairs.
#include <catch2/catch.hpp>

#include "eval/csv.h"
#include "eval/regression.h"
#include "eval/stats.h"
#include "tests/eval/synthetic.h"

using namespace hop;
using synth::run_row;

namespace {

// 100 terrains (50 hills, 50 flat) for feet A and B; `a_falls` / `b_falls` terrains fail
std::vector<RunRow> batch(int a_falls, int b_falls, const char* how = "fell") {
  std::vector<RunRow> runs;
  for (int t = 0; t < 100; ++t) {
    std::string cls = t % 2 ? "flat" : "hills";
    runs.push_back(run_row(t, cls, "A", "base", t < a_falls ? how : "completed"));
    runs.push_back(run_row(t, cls, "B", "base", t < b_falls ? how : "completed"));
  }
  return runs;
}

const RegressionRow& find(const RegressionReport& r, const std::string& foot, const std::string& cls) {
  for (const RegressionRow& row : r.rows)
    if (row.foot == foot && row.terrain_class == cls) return row;
  FAIL("no row");
  return r.rows.front();
}

}  // namespace

TEST_CASE("regression: a constructed regression is found, a steady foot is not", "[eval][regression]") {
  RegressionReport rep = compare_batches(batch(10, 20), batch(30, 20), 0.05, 0.02);
  CHECK(rep.regression);
  REQUIRE(rep.rows.size() == 6);  // A, B x (flat, hills, all)
  CHECK(rep.rows[0].foot == "A");
  CHECK(rep.rows[2].terrain_class == "all");
  const RegressionRow& a = find(rep, "A", "all");
  CHECK(a.pairs == 100);
  CHECK(a.base_falls == 10);
  CHECK(a.cand_falls == 30);
  CHECK(a.base_fall_rate == Approx(0.10));
  CHECK(a.cand_fall_rate == Approx(0.30));
  CHECK(a.base_only_falls == 0);
  CHECK(a.cand_only_falls == 20);
  CHECK(a.p_exact == Approx(mcnemar_exact_p(0, 20)));
  CHECK(a.p_holm == Approx(2 * mcnemar_exact_p(0, 20)));  // Holm over A and B (p = 1)
  CHECK(a.verdict == "regression");
  const RegressionRow& b = find(rep, "B", "all");
  CHECK(b.verdict == "no_difference");
  CHECK(b.p_exact == 1.0);

  std::string table = format_regression_table(rep);
  CHECK(table.find("A/base") != std::string::npos);
  CHECK(table.find("regression") != std::string::npos);
  CHECK(table.substr(table.size() - 11) == "REGRESSION\n");
  CHECK(format_csv(parse_regression_row(format_csv(a), "x")) == format_csv(a));
  CHECK(regression_csv_header() ==
        "foot,variant,terrain_class,pairs,base_falls,cand_falls,base_fall_rate,cand_fall_rate,base_only_falls,"
        "cand_only_falls,p_exact,p_holm,verdict\n");
  CHECK(table.find("base_only") != std::string::npos);
}

TEST_CASE("regression: the margin and alpha both gate the verdict", "[eval][regression]") {
  // the reverse is an improvement, not a regression
  RegressionReport better = compare_batches(batch(30, 20), batch(10, 20), 0.05, 0.02);
  CHECK_FALSE(better.regression);
  CHECK(find(better, "A", "all").verdict == "improvement");
  // a significant rise smaller than the margin is no regression
  RegressionReport small = compare_batches(batch(10, 20), batch(30, 20), 0.05, 0.25);
  CHECK_FALSE(small.regression);
  CHECK(find(small, "A", "all").verdict == "no_difference");
  // a rise of 3 terrains is not significant
  RegressionReport noise = compare_batches(batch(10, 20), batch(13, 20), 0.05, 0.02);
  CHECK_FALSE(noise.regression);
  CHECK(find(noise, "A", "all").verdict == "no_difference");
  // identical batches
  CHECK_FALSE(compare_batches(batch(10, 20), batch(10, 20), 0.05, 0.02).regression);
}

TEST_CASE("regression: a candidate that breaks the simulation is a regression", "[eval][regression]") {
  RegressionReport rep = compare_batches(batch(0, 0), batch(25, 0, "sim_error"), 0.05, 0.02);
  CHECK(rep.regression);
  CHECK(find(rep, "A", "all").cand_falls == 25);
}

TEST_CASE("regression: class rows are diagnosis only", "[eval][regression]") {
  // candidate fails on 10 more hills terrains only: significant on hills alone (p = 0.002),
  // not on all (p = 0.002 too, but margin...) -> check the overall flag follows the "all" rows
  std::vector<RunRow> base = batch(0, 0), cand = base;
  int added = 0;
  for (RunRow& r : cand)
    if (r.foot == "A" && r.terrain_class == "hills" && added < 10) r.outcome = Outcome::fell, ++added;
  RegressionReport rep = compare_batches(base, cand, 0.05, 0.15);
  CHECK(find(rep, "A", "hills").verdict == "regression");  // 0 -> 0.2 on hills
  CHECK(find(rep, "A", "all").verdict == "no_difference");  // 0 -> 0.1 < margin 0.15
  CHECK_FALSE(rep.regression);
}

TEST_CASE("regression: batches with different run sets are not comparable", "[eval][regression]") {
  std::vector<RunRow> base = batch(10, 20), fewer = base, other_terrain = base, renamed = base, twice = base;
  fewer.pop_back();
  CHECK_THROWS_AS(compare_batches(base, fewer, 0.05, 0.02), NotComparable);
  CHECK_THROWS_WITH(compare_batches(base, fewer, 0.05, 0.02), Catch::Contains("terrain 99 B/base is in the baseline only"));
  other_terrain[0].terrain = 1000;
  CHECK_THROWS_AS(compare_batches(base, other_terrain, 0.05, 0.02), NotComparable);
  renamed[3].terrain_class = "rough";
  CHECK_THROWS_WITH(compare_batches(base, renamed, 0.05, 0.02), Catch::Contains("class"));
  twice.push_back(twice[0]);
  CHECK_THROWS_WITH(compare_batches(base, twice, 0.05, 0.02), Catch::Contains("twice"));
}

TEST_CASE("regression: the smallest flaggable rise is the fewest one-way falls McNemar and Holm flag",
          "[eval][regression]") {
  // 120 terrains, three feet: 6 one-way falls give p = 2 / 64, times 3 = 0.094; 7 give 0.047
  hop::DetectableRise d = hop::smallest_flaggable_rise(120, 3, 0.05, 0.02);
  CHECK(d.falls == 7);
  CHECK(d.rise == Approx(7.0 / 120));
  // one label: 6 falls (p 0.031)
  CHECK(hop::smallest_flaggable_rise(120, 1, 0.05, 0.02).falls == 6);
  // the margin is a floor: 1 000 terrains see 7 falls, but a rise under 0.02 is never a regression
  CHECK(hop::smallest_flaggable_rise(1000, 3, 0.05, 0.02).rise == Approx(0.02));
  // 6 terrains and three feet: nothing can be flagged
  CHECK(hop::smallest_flaggable_rise(6, 3, 0.05, 0.02).falls == 0);
  // and the words: a warning for a batch that sees only large changes, none for the default's size
  CHECK_THAT(hop::describe_detectable_rise(12, 3, 0.05, 0.02),
             Catch::StartsWith("warning: ") && Catch::Contains("58.3 points") && Catch::Contains("run more terrains"));
  CHECK_THAT(hop::describe_detectable_rise(6, 3, 0.05, 0.02),
             Catch::StartsWith("warning: ") && Catch::Contains("always says no regression"));
  CHECK_THAT(hop::describe_detectable_rise(120, 3, 0.05, 0.02),
             !Catch::Contains("warning") && Catch::Contains("5.8 points") && Catch::Contains("7 more falls of 120"));
}

TEST_CASE("regression: regression.csv refuses a negative count or a p-value outside [0, 1]", "[eval][regression]") {
  const std::string good = "A,base,all,100,10,30,0.1000,0.3000,0,20,0.000002,0.000004,regression";
  CHECK(parse_regression_row(good, "r.csv:2").pairs == 100);
  auto refuses = [](const std::string& line, const std::string& what) {
    try {
      parse_regression_row(line, "r.csv:2");
      FAIL("accepted " << line);
    } catch (const hop::CsvError& e) {
      CHECK_THAT(e.what(), Catch::Matchers::Contains("r.csv:2: column " + what));
    }
  };
  refuses("A,base,all,100,10,30,0.1000,0.3000,-1,20,0.000002,0.000004,regression", "base_only_falls");
  refuses("A,base,all,-5,10,30,0.1000,0.3000,0,20,0.000002,0.000004,regression", "pairs");
  refuses("A,base,all,100,10,30,0.1000,0.3000,0,20,1.500000,0.000004,regression", "p_exact");
  refuses("A,base,all,100,10,30,1.1000,0.3000,0,20,0.000002,0.000004,regression", "base_fall_rate");
}
