// report_boundary_test.cpp: the failure-boundary section of report.html and the chaos warning.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "eval/boundary.h"
#include "eval/psi.h"
#include "report/report_html.h"

using namespace hop;

namespace {

/// Runs of one foot on hills at 11 levels, falling with a known logistic curve (d50 = 0.5, slope
/// 12) made deterministic: at each level, the share round(n p) of its runs fall.
std::vector<RunRow> curve_runs(const std::string& foot, double d50) {
  std::vector<RunRow> runs;
  int terrain = 0;
  for (int level = 0; level <= 10; ++level) {
    double d = level / 10.0, p = 1 / (1 + std::exp(-12 * (d - d50)));
    int n = 8, falls = static_cast<int>(std::lround(n * p));
    for (int i = 0; i < n; ++i) {
      RunRow r;
      r.terrain = terrain++;
      r.terrain_class = "hills";
      r.foot = foot;
      r.variant = "base";
      r.difficulty = d;
      r.outcome = i < falls ? Outcome::fell : Outcome::completed;
      r.chaos_note = i < falls ? "too_few_strides" : "";
      runs.push_back(r);
    }
  }
  return runs;
}

/// Foot A with d50 0.5 and foot C with d50 0.7 on the same 88 terrains, their logistic boundaries.
ReportData two_feet() {
  ReportData d;
  d.runs = curve_runs("A", 0.5);
  std::vector<RunRow> c = curve_runs("C", 0.7);
  d.runs.insert(d.runs.end(), c.begin(), c.end());
  d.boundaries = compute_boundaries(d.runs);
  return d;
}

}  // namespace

TEST_CASE("report: failure boundaries per class, with d50, band and table", "[report][boundary]") {
  ReportData d = two_feet();
  REQUIRE(d.boundaries.size() == 2);
  REQUIRE(std::isfinite(d.boundaries[0].d50));
  std::string html = boundaries_html(d);
  CHECK(html.find("<h2>Failure boundaries</h2>") != std::string::npos);
  CHECK(html.find("id=\"boundary-hills-svg\"") != std::string::npos);
  // the d50 of each design with its interval, in the table and the band's tooltip
  char a[64];
  std::snprintf(a, sizeof a, "%.2f [%.2f, %.2f]", d.boundaries[0].d50, d.boundaries[0].d50_low, d.boundaries[0].d50_high);
  CHECK(html.find(std::string("A/base: d50 ") + a) != std::string::npos);
  CHECK(html.find(std::string("<td>") + a + "</td>") != std::string::npos);
  // one observed point per level and design
  CHECK(html.find("A/base at d 0.50: 4 of 8 fall") != std::string::npos);
  CHECK(html.find("C/base at d 1.00: 8 of 8 fall") != std::string::npos);
  // whole page: the section is there
  CHECK(report_html(d).find("id=\"boundaries\"") != std::string::npos);
}

TEST_CASE("report: the d50 differences between designs, in the reading of boundaries.csv", "[report][boundary]") {
  ReportData d = two_feet();
  // no differences (a batch written before the file): no fold
  CHECK(boundaries_html(d).find("d50 differences between designs") == std::string::npos);
  for (bool posterior : {false, true}) {
    INFO(posterior);
    d.d50_comparisons = fitted_d50_comparisons(d.runs, posterior);
    REQUIRE(d.d50_comparisons.size() == 1);
    const D50ComparisonRow& r = d.d50_comparisons[0];
    REQUIRE(r.diff_low > 0);  // C's boundary 0.2 above A's, on 88 paired terrains
    const std::string html = boundaries_html(d);
    CHECK_THAT(html, Catch::Contains("d50 differences between designs (1 rows, 1 with a 95 % interval that excludes 0)"));
    char diff[64];
    std::snprintf(diff, sizeof diff, "<td>%.2f [%.2f, %.2f]</td>", r.diff, r.diff_low, r.diff_high);
    CHECK_THAT(html, Catch::Contains(diff));
    // the design whose boundary lies at harder terrain is named, in its colour
    CHECK_THAT(html, Catch::Contains("\">C/base</td>"));
    CHECK_THAT(html, Catch::Contains(posterior ? "the two posteriors' d50" : "a paired bootstrap")
                         || Catch::Contains(posterior ? "the two posteriors&#39; d50" : "a paired bootstrap"));
  }
  // two designs on one curve: not told apart
  std::vector<RunRow> same = curve_runs("A", 0.5), b = curve_runs("B", 0.5);
  same.insert(same.end(), b.begin(), b.end());
  d.runs = same;
  d.boundaries = compute_psi_boundaries(same, PsiGrid{});
  d.d50_comparisons = compare_psi_d50(same, PsiGrid{});
  CHECK_THAT(boundaries_html(d), Catch::Contains("(1 rows, 0 with a 95 % interval that excludes 0)") &&
                                     Catch::Contains("not told apart"));
}

TEST_CASE("report: no levels, no boundaries — said, not drawn", "[report][boundary]") {
  ReportData d;
  d.runs = curve_runs("A", 0.5);
  for (RunRow& r : d.runs) r.difficulty = NAN;
  d.boundaries = compute_boundaries(d.runs);
  CHECK(d.boundaries.empty());
  CHECK(boundaries_html(d).find("No failure boundaries") != std::string::npos);
}

TEST_CASE("report: a warning when most runs are too short for stride chaos", "[report]") {
  std::vector<RunRow> runs = curve_runs("A", 0.5);
  int short_runs = 0;
  for (const RunRow& r : runs) short_runs += r.chaos_note == "too_few_strides";
  // fewer than half too short: no warning
  REQUIRE(2 * short_runs <= static_cast<int>(runs.size()));
  CHECK(chaos_coverage_warning(runs).empty());
  for (RunRow& r : runs) r.chaos_note = "too_few_strides";
  CHECK(chaos_coverage_warning(runs).find("88 of 88 runs have too few strides") != std::string::npos);
  // sim_error runs are not counted
  runs[0].outcome = Outcome::sim_error;
  CHECK(chaos_coverage_warning(runs).find("87 of 87") != std::string::npos);
}
