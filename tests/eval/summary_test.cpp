// summary_test.cpp: summary rows and paired comparisons on hand-built run rows.
#include <catch2/catch.hpp>

#include <cmath>

#include "eval/stats.h"
#include "eval/summary.h"
#include "tests/eval/synthetic.h"

using namespace hop;
using synth::run_row;

namespace {

const SummaryRow& find(const std::vector<SummaryRow>& rows, const std::string& foot, const std::string& cls) {
  for (const SummaryRow& r : rows)
    if (r.foot == foot && r.terrain_class == cls) return r;
  FAIL("no summary row " << foot << " " << cls);
  return rows.front();
}

const ComparisonRow& find(const std::vector<ComparisonRow>& rows, const std::string& a, const std::string& b,
                          const std::string& cls) {
  for (const ComparisonRow& r : rows)
    if (r.a == a && r.b == b && r.terrain_class == cls) return r;
  FAIL("no comparison row " << a << " " << b << " " << cls);
  return rows.front();
}

}  // namespace

TEST_CASE("summary: counts, rates and intervals per foot, variant and class", "[eval][summary]") {
  std::vector<RunRow> runs;
  // foot A: 10 terrains, hills 0..5, flat 6..9; falls on 0, 1, 6 (stalled), sim_error on 9
  for (int t = 0; t < 10; ++t) {
    std::string cls = t < 6 ? "hills" : "flat";
    std::string out = (t == 0 || t == 1) ? "fell" : t == 6 ? "stalled" : t == 9 ? "sim_error" : "completed";
    RunRow r = run_row(t, cls, "A", "base", out);
    r.chaotic = t % 3 == 0 ? 1 : t % 3 == 1 ? 0 : -1;
    runs.push_back(r);
  }
  std::vector<SummaryRow> s = summarize(runs);
  REQUIRE(s.size() == 3);
  // order: flat, hills, all
  CHECK(s[0].terrain_class == "flat");
  CHECK(s[1].terrain_class == "hills");
  CHECK(s[2].terrain_class == "all");

  const SummaryRow& all = find(s, "A", "all");
  CHECK(all.runs == 10);
  CHECK(all.sim_errors == 1);
  CHECK(all.falls == 3);
  CHECK(all.fall_rate == Approx(3.0 / 9));
  Interval ci = wilson_interval(3, 9);
  CHECK(all.fall_ci_low == ci.low);
  CHECK(all.fall_ci_high == ci.high);
  CHECK(all.hops == 9 * 40);
  CHECK(all.slips_per_100_hops == Approx(100.0 * 18 / 360));
  CHECK(all.torque_limited_share == Approx(36.0 / 360));
  CHECK(all.arm_touches_per_100_hops == Approx(100.0 * 9 / 360));
  CHECK(all.mean_distance_m == Approx(20.0 + (0 + 1 + 2 + 3 + 4 + 5 + 6 + 7 + 8) / 9.0));
  // CVs 0.01 (1 + t % 5) for t = 0..8: 0.01 0.02 0.03 0.04 0.05 0.01 0.02 0.03 0.04 -> median 0.03
  CHECK(all.median_stride_cv == Approx(0.03));
  // chaotic flags over t = 0..8: 1 0 - 1 0 - 1 0 -  -> 3 of 6
  CHECK(all.chaotic_share == Approx(0.5));

  const SummaryRow& flat = find(s, "A", "flat");
  CHECK(flat.runs == 4);
  CHECK(flat.falls == 1);
  CHECK(flat.fall_rate == Approx(1.0 / 3));
  const SummaryRow& hills = find(s, "A", "hills");
  CHECK(hills.falls == 2);
  CHECK(hills.fall_rate == Approx(2.0 / 6));
}

TEST_CASE("summary: a group of only sim_errors has empty rates", "[eval][summary]") {
  std::vector<RunRow> runs = {run_row(0, "flat", "C", "base", "sim_error")};
  runs[0].stride_cv = NAN;
  std::vector<SummaryRow> s = summarize(runs);
  REQUIRE(s.size() == 2);
  CHECK(std::isnan(s[1].fall_rate));
  CHECK(std::isnan(s[1].fall_ci_low));
  CHECK(std::isnan(s[1].slips_per_100_hops));
  CHECK(std::isnan(s[1].median_stride_cv));
  CHECK(std::isnan(s[1].chaotic_share));
}

TEST_CASE("summary: rows sorted by foot, variant, class with all last", "[eval][summary]") {
  std::vector<RunRow> runs;
  for (const char* foot : {"C", "A", "B"})
    for (const char* var : {"k010", "k008"})
      for (int t = 0; t < 4; ++t) runs.push_back(run_row(t, t % 2 ? "steps" : "rough", foot, var, "completed"));
  std::vector<SummaryRow> s = summarize(runs);
  REQUIRE(s.size() == 3 * 2 * 3);
  CHECK(s[0].foot == "A");
  CHECK(s[0].variant == "k008");
  CHECK(s[0].terrain_class == "rough");
  CHECK(s[2].terrain_class == "all");
  CHECK(s[3].variant == "k010");
  CHECK(s.back().foot == "C");
  CHECK(s.back().terrain_class == "all");
}

TEST_CASE("compare_pairs: 2x2 tables, McNemar and Holm per class", "[eval][summary]") {
  // 24 terrains: 12 hills, 12 flat. A falls on hills 0..9, B on hills 0..1 (and flat 12);
  // C falls exactly where A does.
  std::vector<RunRow> runs;
  for (int t = 0; t < 24; ++t) {
    std::string cls = t < 12 ? "hills" : "flat";
    runs.push_back(run_row(t, cls, "A", "base", t < 10 ? "fell" : "completed"));
    runs.push_back(run_row(t, cls, "B", "base", (t < 2 || t == 12) ? "stalled" : "completed"));
    runs.push_back(run_row(t, cls, "C", "base", t < 10 ? "fell" : "completed"));
  }
  std::vector<ComparisonRow> c = compare_pairs(runs, 0.05);
  // 3 pairs x (flat, hills, all)
  REQUIRE(c.size() == 9);
  CHECK(c[0].a == "A/base");
  CHECK(c[0].b == "B/base");
  CHECK(c[0].terrain_class == "flat");
  CHECK(c[2].terrain_class == "all");

  const ComparisonRow& ab = find(c, "A/base", "B/base", "all");
  CHECK(ab.pairs == 24);
  CHECK(ab.a_only_falls == 8);
  CHECK(ab.b_only_falls == 1);
  CHECK(ab.both_fall == 2);
  CHECK(ab.neither == 13);
  CHECK(ab.p_exact == Approx(mcnemar_exact_p(8, 1)));
  // family "all": p(A,B) = p(8,1) = 0.039, p(A,C) = 1, p(B,C) = p(1,8) = 0.039
  std::vector<double> holm = holm_adjust({mcnemar_exact_p(8, 1), 1.0, mcnemar_exact_p(1, 8)});
  CHECK(ab.p_holm == Approx(holm[0]));
  CHECK(ab.p_holm == Approx(3 * 0.0390625));
  CHECK(ab.verdict == "no_difference");  // 0.117 after Holm

  const ComparisonRow& ac = find(c, "A/base", "C/base", "all");
  CHECK(ac.a_only_falls == 0);
  CHECK(ac.b_only_falls == 0);
  CHECK(ac.both_fall == 10);
  CHECK(ac.p_exact == 1.0);
  CHECK(ac.verdict == "no_difference");

  const ComparisonRow& ab_hills = find(c, "A/base", "B/base", "hills");
  CHECK(ab_hills.pairs == 12);
  CHECK(ab_hills.a_only_falls == 8);
  CHECK(ab_hills.b_only_falls == 0);

  // at a looser alpha the verdict names the better one
  std::vector<ComparisonRow> loose = compare_pairs(runs, 0.20);
  CHECK(find(loose, "A/base", "B/base", "all").verdict == "b_better");
  CHECK(find(loose, "B/base", "C/base", "all").verdict == "a_better");
}

TEST_CASE("compare_pairs: unmatched terrains and sim_errors are left out of the pairs", "[eval][summary]") {
  std::vector<RunRow> runs = {
      run_row(0, "flat", "A", "base", "fell"),      run_row(0, "flat", "B", "base", "completed"),
      run_row(1, "flat", "A", "base", "sim_error"), run_row(1, "flat", "B", "base", "fell"),
      run_row(2, "flat", "A", "base", "fell"),  // B did not run terrain 2
  };
  std::vector<ComparisonRow> c = compare_pairs(runs, 0.05);
  REQUIRE(c.size() == 2);
  CHECK(c[1].terrain_class == "all");
  CHECK(c[1].pairs == 1);
  CHECK(c[1].a_only_falls == 1);
}

TEST_CASE("compare_pairs: a strong paired difference is significant after Holm", "[eval][summary]") {
  std::vector<RunRow> runs;
  for (int t = 0; t < 60; ++t) {
    runs.push_back(run_row(t, "hills", "A", "anti_slip", t < 5 ? "fell" : "completed"));
    runs.push_back(run_row(t, "hills", "A", "no_anti_slip", t < 30 ? "fell" : "completed"));
  }
  std::vector<ComparisonRow> c = compare_pairs(runs, 0.05);
  const ComparisonRow& r = find(c, "A/anti_slip", "A/no_anti_slip", "all");
  CHECK(r.a_only_falls == 0);
  CHECK(r.b_only_falls == 25);
  CHECK(r.p_exact == Approx(2 * std::pow(0.5, 25)));
  CHECK(r.verdict == "a_better");
}
