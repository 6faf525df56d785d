// report_charts_test.cpp: the page's charts read as its tables do — a share is written the same way
// in both, a share's axis ends at 100 %, and a boundary legend of many designs stays clear of the
// axis title.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include "eval/summary.h"
#include "report/report_html.h"

using namespace hop;

namespace {

RunRow run(int terrain, const std::string& foot, const std::string& variant) {
  RunRow r;
  r.terrain = terrain;
  r.terrain_class = "hills";
  r.foot = foot;
  r.variant = variant;
  r.sim_time_s = 40;
  r.distance_m = 10;
  r.hops = 10000;
  r.peak_force_bw = 3;
  return r;
}

// the <svg> element whose id is `id`, "" when the page has none
std::string svg_of(const std::string& html, const std::string& id) {
  std::size_t p = html.find("id=\"" + id + "-svg\"");
  if (p == std::string::npos) return "";
  p = html.rfind("<svg", p);
  return html.substr(p, html.find("</svg>", p) + 6 - p);
}

// the y values of every <text> element of an svg
std::vector<double> text_ys(const std::string& svg) {
  std::vector<double> ys;
  for (std::size_t p = svg.find("<text"); p != std::string::npos; p = svg.find("<text", p + 5)) {
    const std::size_t y = svg.find(" y=\"", p);
    if (y != std::string::npos && y < svg.find('>', p)) ys.push_back(std::atof(svg.c_str() + y + 4));
  }
  return ys;
}

}  // namespace

TEST_CASE("report charts: a share reads as in the table, and its axis ends at 100 %", "[report]") {
  ReportData d;
  d.runs = {run(0, "A", "base"), run(1, "A", "base")};
  d.runs[0].stop_stances = 1;             // 1 in 20000 stances: 0.005 %
  d.runs[0].torque_limited_stances = 10000;  // every stance of both runs
  d.runs[1].torque_limited_stances = 10000;
  d.summary = summarize(d.runs);
  const std::string html = report_html(d);
  const std::string stop = svg_of(html, "stop-stances");
  REQUIRE_FALSE(stop.empty());
  CHECK(stop.find(">0.0 %<") != std::string::npos);
  CHECK(stop.find(">0.00500 %<") == std::string::npos);
  const std::string tl = svg_of(html, "torque-limited");
  REQUIRE_FALSE(tl.empty());
  CHECK(tl.find(">100.0 %<") != std::string::npos);  // the bar's label
  CHECK(tl.find(">100<") != std::string::npos);      // the top tick
  CHECK(tl.find(">120<") == std::string::npos);
  CHECK(tl.find(">150<") == std::string::npos);
}

TEST_CASE("report charts: the boundary legend of 36 designs stays above the axis title", "[report][boundary]") {
  ReportData d;
  for (const char* f : {"A", "B", "C"})
    for (int v = 0; v < 12; ++v) {
      BoundaryRow b;
      b.foot = f;
      b.variant = "variant-" + std::to_string(v);
      b.terrain_class = "hills";
      b.runs = 40;
      b.falls = 20;
      b.d50 = 0.5;
      b.d50_low = 0.4;
      b.d50_high = 0.6;
      b.slope = 8;
      d.boundaries.push_back(b);
      d.runs.push_back(run(0, f, b.variant));
    }
  d.summary = summarize(d.runs);
  const std::string svg = svg_of(report_html(d), "boundary-hills");
  REQUIRE_FALSE(svg.empty());
  // the axis title's line, and every legend entry's line (each names its variant)
  double title_y = -1;
  std::vector<double> legend_ys;
  for (std::size_t p = svg.find("<text"); p != std::string::npos; p = svg.find("<text", p + 5)) {
    const std::string el = svg.substr(p, svg.find("</text>", p) - p);
    const double y = text_ys(el).empty() ? -1 : text_ys(el).front();
    if (el.find(">terrain difficulty d") != std::string::npos) title_y = y;
    if (el.find("variant-") != std::string::npos) legend_ys.push_back(y);
  }
  REQUIRE(title_y > 0);
  REQUIRE(legend_ys.size() == 36);
  for (double y : legend_ys) CHECK(y <= title_y - 12);
  // the chart is as tall as its legend needs: more than the one-row chart's 300
  const std::size_t vb = svg.find("viewBox=\"0 0 420.0 ");
  REQUIRE(vb != std::string::npos);
  CHECK(std::atof(svg.c_str() + vb + 19) > 300);
}

TEST_CASE("report charts: the page says what a comparison of batches of its size can flag", "[report]") {
  auto page_for = [](int terrains) {
    ReportData d;
    for (int t = 0; t < terrains; ++t)
      for (const char* f : {"A", "B", "C"}) d.runs.push_back(run(t, f, "base"));
    d.summary = summarize(d.runs);
    return report_html(d);
  };
  // 120 terrains, 3 labels: 7 falls, 5.8 points (the line run and compare print)
  const std::string big = page_for(120);
  CHECK(big.find("can flag a fall-rate rise of 5.8 points or more") != std::string::npos);
  CHECK(big.find("Too small to see a change") == std::string::npos);
  // 12 terrains: 58 points, a warning on the page
  const std::string small = page_for(12);
  CHECK(small.find("Too small to see a change:</strong> A comparison of batches like this can flag a fall-rate "
                   "rise of 58.3 points") != std::string::npos);
  // 3 terrains: nothing can be flagged
  CHECK(page_for(3).find("no change of the fall rate can be flagged") != std::string::npos);
}
