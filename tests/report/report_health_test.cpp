// report_health_test.cpp: the friction-cone section of report.html from hand-made summary rows.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "eval/summary.h"
#include "report/report_health.h"

using namespace hop;

namespace {

SummaryRow all_row(const std::string& foot, double excess, double infeasible) {
  SummaryRow s;
  s.foot = foot;
  s.variant = "base";
  s.terrain_class = "all";
  s.runs = 3;
  s.hops = 120;
  s.cone_excess_share = excess;
  s.cone_infeasible_share = infeasible;
  return s;
}

RunRow run(int terrain, const std::string& foot, double excess) {
  RunRow r;
  r.terrain = terrain;
  r.terrain_class = "flat";
  r.foot = foot;
  r.variant = "base";
  r.cone_excess_share = excess;
  return r;
}

}  // namespace

TEST_CASE("report health: the cone shares per design, bold above 1 %, worst runs first", "[report]") {
  ReportData d;
  d.summary = {all_row("A", 0.0312, 0.0), all_row("B", 0.004, 0.0013), all_row("C", NAN, NAN)};
  SummaryRow flat = all_row("A", 0.5, 0.5);
  flat.terrain_class = "flat";  // only the "all" rows are shown
  d.summary.push_back(flat);
  d.runs = {run(0, "A", 0.01), run(1, "A", 0.08), run(2, "A", 0.002), run(3, "A", 0.03), run(0, "B", 0.004)};
  const std::string html = cone_health_html(d, 12);
  CHECK(html.find("<section id=\"cone-health\">") == 0);
  CHECK(html.find("<tr><td>A/base</td><td>3</td><td>120</td><td><b>3.12 %</b></td><td>0.00 %</td>") != std::string::npos);
  CHECK(html.find("<tr><td>B/base</td><td>3</td><td>120</td><td>0.40 %</td><td>0.13 %</td>") != std::string::npos);
  CHECK(html.find("50.00 %") == std::string::npos);
  // unknown shares (a batch written before the columns) are a dash, never a made-up number
  CHECK(html.find("<tr><td>C/base</td><td>3</td><td>120</td><td>\xE2\x80\x93</td><td>\xE2\x80\x93</td>") !=
        std::string::npos);
  CHECK(html.find("nan") == std::string::npos);
  // the three worst runs of A, largest excess first
  CHECK(html.find("T0001 flat 8.0 %, T0003 flat 3.0 %, T0000 flat 1.0 %") != std::string::npos);
  // at most max_variants variants, the first in config order
  d.runs.push_back(run(0, "A", 0.5));
  d.runs.back().variant = "v2";
  SummaryRow v2 = all_row("A", 0.2, 0.0);
  v2.variant = "v2";
  d.summary.push_back(v2);
  CHECK(cone_health_html(d, 2).find("A/v2") != std::string::npos);
  CHECK(cone_health_html(d, 1).find("A/v2") == std::string::npos);
}

TEST_CASE("report health: a batch without runs says so", "[report]") {
  const std::string html = cone_health_html(ReportData{}, 12);
  CHECK(html.find("No runs.") != std::string::npos);
  CHECK(html.find("</section>") != std::string::npos);
}
