// strobe_svg_test.cpp: what the strobe picture and report.html tell a reader: metre axes
// at equal scales, the stance/flight legend, the time span, the fall's place and cause; the source
// files of terrains read with --terrain-file, and the backward hops per design.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "eval/csv.h"
#include "report/report_html.h"
#include "report/strobe_svg.h"
#include "terrain/terrain_io.h"
#include "tests/report/browser/report_sample.h"
#include "tests/test_util.h"

using namespace hop;

namespace {

// flat ground from 0 to 10 m
Terrain flat() {
  Terrain t;
  t.terrain_class = "flat";
  Segment s;
  s.x0 = 0, s.y0 = 0, s.x1 = 10, s.y1 = 0;
  t.segments.push_back(s);
  return t;
}

// a hopper moving from x = 3 to 5 m between t = 10 and 12 s: stance in the first half of every 0.5 s
std::vector<TraceSample> trace() {
  std::vector<TraceSample> tr;
  for (int k = 0; k <= 40; ++k) {
    TraceSample s;
    s.t = 10 + 0.05 * k;
    const double x = 3 + 0.05 * k;
    s.hip[0] = x, s.hip[1] = 1.0;
    s.ankle[0] = x + 0.1, s.ankle[1] = 0.1;
    s.arm[0][0] = x - 0.4, s.arm[0][1] = 1.1;
    s.arm[1][0] = x + 0.4, s.arm[1][1] = 1.1;
    s.pose[0][1] = 1.1;
    s.stance_law = (k % 10) < 5;
    tr.push_back(s);
  }
  return tr;
}

// (value, pixel position) of the numeric tick labels anchored `anchor`
std::vector<std::pair<double, double>> ticks(const std::string& svg, const std::string& anchor, int coord) {
  std::vector<std::pair<double, double>> out;
  const std::regex re("<text x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" text-anchor=\"" + anchor + "\">(-?[0-9.]+)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.emplace_back(std::atof((*it)[3].str().c_str()), std::atof((*it)[coord].str().c_str()));
  return out;
}

}  // namespace

TEST_CASE("strobe svg: metre axes at equal scales, legend, time span and the fall", "[report]") {
  StrobeEnd end;
  end.outcome = "fell", end.cause = "tilt", end.t_s = 11.9, end.x_m = 4.8;
  const std::string svg = strobe_svg(flat(), trace(), 0.05, "T0003 (flat), foot B, variant base: fell", end);
  // axes in metres: ticks every metre or half metre, the same px per metre across and up
  REQUIRE(svg.find("class=\"axes\"") != std::string::npos);
  CHECK(svg.find(">x (m)</text>") != std::string::npos);
  CHECK(svg.find(">y (m)</text>") != std::string::npos);
  auto xs = ticks(svg, "middle", 1), ys = ticks(svg, "end", 2);
  REQUIRE(xs.size() >= 3);
  REQUIRE(ys.size() >= 2);
  const double across = (xs.back().second - xs.front().second) / (xs.back().first - xs.front().first);
  const double up = -(ys.back().second - ys.front().second) / (ys.back().first - ys.front().first);
  CHECK(across == Approx(up).epsilon(1e-3));
  CHECK(xs.front().first <= 3.0);  // the visited range is on the axis
  CHECK(xs.back().first >= 5.0);
  // the legend: stance red, flight blue, the fall's symbol
  const std::size_t legend = svg.find("class=\"legend\"");
  REQUIRE(legend != std::string::npos);
  CHECK(svg.find("stroke=\"#c03020\" stroke-width=\"3\"/><text x=\"32.0\" y=\"54.0\">stance", legend) != std::string::npos);
  CHECK(svg.find(">flight</text>", legend) != std::string::npos);
  CHECK(svg.find("stroke=\"#2050c0\"", legend) < svg.find(">flight</text>", legend));
  CHECK(svg.find(">fall</text>", legend) != std::string::npos);
  // the strokes use the legend's colours
  CHECK(svg.find("stroke=\"#c03020\" stroke-width=\"1.2\"") != std::string::npos);
  CHECK(svg.find("stroke=\"#2050c0\" stroke-width=\"1.2\"") != std::string::npos);
  // the time span
  CHECK(svg.find("class=\"time-span\"") != std::string::npos);
  CHECK(svg.find("t = 10.00 s to 12.00 s, the outline every 50 ms") != std::string::npos);
  // the fall: cause, time and place, drawn at x = 4.8 m on the axis' own scale
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex("<g class=\"fall\">\n<line x1=\"([-0-9.]+)\"")));
  const double px = std::atof(m[1].str().c_str());
  CHECK(px == Approx(xs.front().second + (4.8 - xs.front().first) * across).margin(0.2));
  CHECK(svg.find("fall (tilt) at t = 11.90 s, x = 4.80 m</text>") != std::string::npos);
  // the ground beyond the drawn x range is clipped: the drawing area is a nested <svg>
  CHECK(svg.find("<svg x=\"56.0\" y=\"62.0\"") != std::string::npos);
  // a fall beyond the drawn range is named, not drawn at the edge as if it were there
  StrobeEnd far = end;
  far.x_m = 9.5;
  const std::string fs = strobe_svg(flat(), trace(), 0.05, "x", far);
  const std::size_t g = fs.find("<g class=\"fall\">");
  REQUIRE(g != std::string::npos);
  CHECK(fs.find("x = 9.50 m (outside the picture)", g) != std::string::npos);
  CHECK(fs.find("<line", g) == std::string::npos);
  // a completed run has no fall marker, a sim_error is named as such
  CHECK(strobe_svg(flat(), trace(), 0.05, "done").find("class=\"fall\"") == std::string::npos);
  CHECK(strobe_svg(flat(), trace(), 0.05, "done").find(">fall</text>") == std::string::npos);
  end.outcome = "sim_error", end.cause = "sim_error";
  CHECK(strobe_svg(flat(), trace(), 0.05, "x", end).find("sim_error at t = 11.90 s") != std::string::npos);
  // a runs.csv row gives the same end
  RunRow r;
  r.outcome = Outcome::stalled, r.fall_cause = FallCause::stall, r.fall_time_s = 11.5, r.fall_x_m = 4.5;
  CHECK(strobe_svg(flat(), trace(), 0.05, "x", strobe_end_of(r)).find("fall (stall) at t = 11.50 s, x = 4.50 m") !=
        std::string::npos);
  // the title is text, never markup
  CHECK(strobe_svg(flat(), trace(), 0.05, "<b>&").find("&lt;b&gt;&amp;") != std::string::npos);
}

TEST_CASE("report: terrains read from files are named, backward hops counted per design", "[report]") {
  hoptest::TempDir d;
  std::vector<RunRow> runs = hoptest::write_sample_batch(d.path);
  // terrain 1 came from a user's file (as `run --terrain-file` writes terrains.csv)
  std::string terrains = terrains_csv_header();
  for (int i = 0; i < 6; ++i) terrains += terrains_csv_row(hoptest::sample_terrain(i), i == 1 ? "/home/u/my-hill.csv" : "");
  hoptest::write_file(d.path + "/terrains.csv", terrains);
  ReportData data = read_report_data(d.path);
  REQUIRE(data.terrain_sources.size() == 1);
  CHECK(data.terrain_sources.at(1) == "/home/u/my-hill.csv");  // the path as the batch was given it
  // one run with two backward hops, one of them 0.8 m
  for (RunRow& r : data.runs)
    if (r.terrain == 2 && r.foot == "A" && r.variant == "base") r.backward_hops = 2;
  for (StrideRow& s : data.strides)
    if (s.terrain == 2 && s.foot == "A" && s.variant == "base" && s.stride < 2) s.length_m = s.stride ? -0.8 : -0.1;
  const std::string page = report_html(data);
  const std::size_t src = page.find("<section id=\"terrain-sources\">");
  REQUIRE(src != std::string::npos);
  CHECK(page.find("<td>T0001</td><td>/home/u/my-hill.csv</td>", src) != std::string::npos);
  const std::size_t bh = page.find("<section id=\"backward-hops\">");
  REQUIRE(bh != std::string::npos);
  const std::size_t row = page.find("<tr><td>A/base</td>", bh);
  REQUIRE(row != std::string::npos);
  const std::string a_row = page.substr(row, page.find("</tr>", row) - row);
  CHECK(a_row.find("<td>2</td>") != std::string::npos);           // backward hops
  CHECK(a_row.find("<td>-0.800 m</td><td>T0002 hills</td>") != std::string::npos);
  // a batch of generated terrains has no sources section; a batch before backward_hops shows a dash
  hoptest::TempDir e;
  hoptest::write_sample_batch(e.path);
  ReportData plain = read_report_data(e.path);
  for (RunRow& r : plain.runs) r.backward_hops = -1;
  const std::string p2 = report_html(plain);
  CHECK(p2.find("terrain-sources") == std::string::npos);
  const std::size_t r2 = p2.find("<tr><td>A/base</td>", p2.find("<section id=\"backward-hops\">"));
  CHECK(p2.substr(r2, p2.find("</tr>", r2) - r2).find("<td>\xE2\x80\x93</td>") != std::string::npos);
}
