// report_html_test.cpp: report.html on small hand-made batch directories.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tests/report/browser/report_sample.h"
#include "eval/csv.h"
#include "eval/summary.h"
#include "config/config.h"
#include "report/report_html.h"
#include "report/svg_chart.h"
#include "tests/test_util.h"

using hoptest::SampleBatch;
using hoptest::TempDir;

namespace {

std::string page_of(const std::string& dir) { return hop::report_html(hop::read_report_data(dir)); }

int count_of(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

}  // namespace

TEST_CASE("report: page is self-contained and has every chart", "[report]") {
  TempDir d;
  hoptest::write_sample_batch(d.path);
  std::string html = page_of(d.path);
  REQUIRE(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(html.find("</html>") != std::string::npos);
  // no network, no external script or stylesheet
  CHECK(html.find("http://") == std::string::npos);
  CHECK(html.find("https://") == std::string::npos);
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find("url(http") == std::string::npos);
  for (const char* id : {"fall-rate", "slips", "model-health", "cone-health", "comparisons", "return-maps", "fall-sites", "strobe"})
    CHECK(html.find(std::string("<section id=\"") + id + "\"") != std::string::npos);
  // the batch facts from manifest.json
  CHECK(html.find("abc123def456") != std::string::npos);
  CHECK(html.find("100.2") != std::string::npos);  // wall seconds
  // every (foot, variant) of the sample has a fall-rate bar per class: 6 labels x (all, hills, slippery)
  std::size_t fr = html.find("<section id=\"fall-rate\""), fr_end = html.find("</section>", fr);
  CHECK(count_of(html.substr(fr, fr_end - fr), "<rect x=") >= 18);
  // a comparison table row per (pair, class): 15 pairs x 3 classes
  CHECK(count_of(html, "<td class=\"verdict") == 15 * 3);
}

TEST_CASE("report: numbers on the page match the runs", "[report]") {
  TempDir d;
  std::vector<hop::RunRow> runs = hoptest::write_sample_batch(d.path);
  hop::ReportData data = hop::read_report_data(d.path);
  REQUIRE(data.runs.size() == runs.size());
  // summary.csv read back equals what summarize() gives
  std::vector<hop::SummaryRow> s = hop::summarize(runs);
  REQUIRE(data.summary.size() == s.size());
  std::string html = hop::report_html(data);
  for (const hop::SummaryRow& r : s) {
    if (r.terrain_class != "all") continue;
    std::string tip = hop::run_label(r.foot, r.variant) + ", all: " + std::to_string(r.falls) + " falls / " +
                      std::to_string(r.runs) + " runs";
    CHECK(html.find(tip) != std::string::npos);
  }
  // every fall is placed on its terrain, with the slope of the ground there
  int falls = 0;
  for (const hop::RunRow& r : runs) falls += hop::is_fall(r) ? 1 : 0;
  REQUIRE(falls > 0);
  REQUIRE(static_cast<int>(data.fall_sites.size()) == falls);
  for (const hop::FallSite& f : data.fall_sites) {
    hop::Terrain t = hoptest::sample_terrain(f.terrain);
    CHECK(f.slope_deg == Approx(hop::ground_slope_at(t, f.x_m) * 180 / M_PI).margin(1e-9));
    CHECK(f.mu_s == t.segments[static_cast<std::size_t>(hop::segment_index_at(t, f.x_m))].material.mu_s);
  }
}

TEST_CASE("report: skids next to slips, and the model health per foot and variant", "[report]") {
  TempDir d;
  std::vector<hop::RunRow> runs = hoptest::write_sample_batch(d.path);
  hop::ReportData data = hop::read_report_data(d.path);
  std::string html = hop::report_html(data);
  auto section = [&](const std::string& id) {
    std::size_t s = html.find("<section id=\"" + id + "\""), e = html.find("</section>", s);
    REQUIRE(s != std::string::npos);
    return html.substr(s, e - s);
  };
  const std::string slips = section("slips"), health = section("model-health");
  // slips and skids side by side, then the clipping
  std::size_t sl = slips.find("id=\"slips-per-hop-svg\""), sk = slips.find("id=\"skids-per-hop-svg\""),
              tl = slips.find("id=\"torque-limited-svg\"");
  CHECK(sl < sk);
  CHECK(sk < tl);
  CHECK(tl != std::string::npos);
  CHECK(health.find("id=\"stop-stances-svg\"") != std::string::npos);
  CHECK(health.find("id=\"peak-force-svg\"") != std::string::npos);
  // (the numbers as summary.csv holds them)
  REQUIRE(data.summary.size() == hop::summarize(runs).size());
  for (const hop::SummaryRow& r : data.summary) {
    if (r.terrain_class != "all") continue;
    const std::string label = hop::run_label(r.foot, r.variant);
    // the bars' numbers are the summary's
    CHECK(slips.find(label + ": " + hop::fmt_sig(r.skids_per_100_hops, 3) + " over " + std::to_string(r.hops) +
                     " hops") != std::string::npos);
    CHECK(health.find(label + ": " + hop::fmt_sig(r.stop_stance_share * 100, 3) + " % over " +
                      std::to_string(r.hops) + " hops") != std::string::npos);
    CHECK(health.find(label + ": median run " + hop::fmt_sig(r.peak_force_bw, 3) + " weights") != std::string::npos);
    // the table: stop stances and peak force of the median and the highest run
    long long stops = 0;
    double high = 0;
    for (const hop::RunRow& x : runs)
      if (x.foot == r.foot && x.variant == r.variant) stops += x.stop_stances, high = std::max(high, x.peak_force_bw);
    CHECK(health.find("<tr><td>" + label + "</td><td>" + std::to_string(r.runs) + "</td><td>" +
                      std::to_string(r.hops) + "</td><td>" + std::to_string(stops) + "</td>") != std::string::npos);
    CHECK(health.find("<td>" + hop::fmt_fixed(r.peak_force_bw, 2) + "</td><td>" + hop::fmt_fixed(high, 2) + "</td>") !=
          std::string::npos);
  }
  // the design bound of 6 body weights is drawn
  CHECK(health.find("6 \xC3\x97 weight") != std::string::npos);
}

TEST_CASE("report: runs without the hopper's weight have no peak force, and no made-up one", "[report]") {
  TempDir d;
  SampleBatch b;
  b.weights = false;
  hoptest::write_sample_batch(d.path, b);
  std::string html = page_of(d.path);
  std::size_t s = html.find("<section id=\"model-health\""), e = html.find("</section>", s);
  std::string health = html.substr(s, e - s);
  CHECK(health.find("no data") != std::string::npos);
  CHECK(health.find(": median run ") == std::string::npos);
  CHECK(html.find("nan") == std::string::npos);
  CHECK(html.find("inf") == std::string::npos);
}

TEST_CASE("report: a summary.csv of an older version is recomputed; an older runs.csv is refused", "[report]") {
  TempDir d;
  std::vector<hop::RunRow> runs = hoptest::write_sample_batch(d.path);
  // summary.csv without the skid and health columns
  std::string text = hop::summary_csv_header();
  text.erase(text.find(",skids_per_100_hops"));
  hoptest::write_file(d.path + "/summary.csv", text + "\n");
  hop::ReportData data = hop::read_report_data(d.path);
  REQUIRE(data.warnings.size() == 1);
  CHECK(data.warnings[0].find("recomputed from runs.csv") != std::string::npos);
  REQUIRE(data.summary.size() == hop::summarize(runs).size());
  CHECK(data.summary.back().skids_per_100_hops == hop::summarize(runs).back().skids_per_100_hops);
  // runs.csv without them: the page cannot be made from it
  std::string old = hop::runs_csv_header();
  old.erase(old.find(",skid_events"));
  hoptest::write_file(d.path + "/runs.csv", old + "\n");
  CHECK_THROWS_AS(hop::read_report_data(d.path), hop::CsvError);
}

TEST_CASE("report: summary and comparisons are recomputed when their files are missing", "[report]") {
  TempDir d;
  std::vector<hop::RunRow> runs = hoptest::write_sample_batch(d.path);
  std::remove((d.path + "/summary.csv").c_str());
  std::remove((d.path + "/comparisons.csv").c_str());
  hop::ReportData data = hop::read_report_data(d.path);
  CHECK(data.summary.size() == hop::summarize(runs).size());
  CHECK(data.comparisons.size() == hop::compare_pairs(runs, 0.05).size());
  CHECK(data.warnings.empty());
}

TEST_CASE("report: strings from the files are escaped", "[report]") {
  TempDir d;
  SampleBatch b;
  b.feet = {"A", "C"};
  b.variants = {"base", "x<&>y"};
  hoptest::write_sample_batch(d.path, b);
  std::string html = page_of(d.path);
  CHECK(html.find("x&lt;&amp;&gt;y") != std::string::npos);
  CHECK(html.find("x<&>y") == std::string::npos);
  CHECK(html.find("<&>") == std::string::npos);
  CHECK(hop::html_escape("a\"b'c") == "a&quot;b&#39;c");
}

TEST_CASE("report: survives a batch with no falls, no strides and one foot", "[report]") {
  TempDir d;
  SampleBatch b;
  b.feet = {"B"};
  b.variants = {"base"};
  b.terrains = 2;
  b.falls = false;
  b.strides = false;
  b.manifest = false;
  hoptest::write_sample_batch(d.path, b);
  hop::ReportData data = hop::read_report_data(d.path);
  CHECK(data.fall_sites.empty());
  CHECK(data.strides.empty());
  CHECK(data.comparisons.empty());
  std::string html = hop::report_html(data);
  for (const char* id : {"fall-rate", "slips", "model-health", "cone-health", "comparisons", "return-maps", "fall-sites", "strobe"})
    CHECK(html.find(std::string("<section id=\"") + id + "\"") != std::string::npos);
  CHECK(html.find("No falls in this batch.") != std::string::npos);
  CHECK(html.find("nothing to compare") != std::string::npos);
  CHECK(html.find("enough strides") != std::string::npos);
  CHECK(html.find("manifest.json: missing") != std::string::npos);
  CHECK(html.find("nan") == std::string::npos);
  CHECK(html.find("inf") == std::string::npos);
}

TEST_CASE("report: a batch with zero runs still gives a page", "[report]") {
  TempDir d;
  SampleBatch b;
  b.terrains = 0;
  hoptest::write_sample_batch(d.path, b);
  std::string html = page_of(d.path);
  CHECK(html.find("0 runs on 0 terrains") != std::string::npos);
  CHECK(html.find("</html>") != std::string::npos);
}

TEST_CASE("report: the page is the same for the same directory", "[report]") {
  TempDir d;
  hoptest::write_sample_batch(d.path);
  CHECK(page_of(d.path) == page_of(d.path));
}

TEST_CASE("report: strobe samples are falls first, one foot after another", "[report]") {
  TempDir d;
  std::vector<hop::RunRow> runs = hoptest::write_sample_batch(d.path);
  int falls = 0;
  for (const hop::RunRow& r : runs) falls += hop::is_fall(r) ? 1 : 0;
  REQUIRE(falls >= 6);
  std::vector<hop::RunRow> p = hop::pick_strobe_runs(runs, 6);
  REQUIRE(p.size() == 6);
  for (const hop::RunRow& r : p) CHECK(hop::is_fall(r));
  CHECK(p[0].foot == "A");
  CHECK(p[1].foot == "B");
  CHECK(p[2].foot == "C");
  CHECK(p[3].foot == "A");
  // more samples than falls: the falls, then the others
  std::vector<hop::RunRow> all = hop::pick_strobe_runs(runs, static_cast<int>(runs.size()) + 5);
  CHECK(all.size() == runs.size());
  for (int i = 0; i < falls; ++i) CHECK(hop::is_fall(all[static_cast<std::size_t>(i)]));
  CHECK_FALSE(hop::is_fall(all[static_cast<std::size_t>(falls)]));
  CHECK(hop::pick_strobe_runs(runs, 0).empty());
}

TEST_CASE("report: return maps show a periodic and a chaotic run per foot", "[report]") {
  TempDir d;
  hoptest::write_sample_batch(d.path);
  hop::ReportData data = hop::read_report_data(d.path);
  std::vector<hop::ReturnMapPick> picks = hop::pick_return_map_runs(data.runs, data.strides);
  REQUIRE(picks.size() == 6);
  for (std::size_t i = 0; i < picks.size(); i += 2) {
    CHECK(picks[i].kind == "periodic");
    CHECK(picks[i].run.stride_period == 2);
    CHECK(picks[i + 1].kind == "chaotic");
    CHECK(picks[i + 1].run.chaotic == 1);
    CHECK(picks[i].run.foot == picks[i + 1].run.foot);
  }
  // one point per consecutive pair of strides
  std::string html = hop::report_html(data);
  std::size_t s = html.find("<section id=\"return-maps\""), e = html.find("</section>", s);
  int points = count_of(html.substr(s, e - s), "<circle ");
  int expected = 0;
  for (const hop::ReturnMapPick& p : picks) {
    int n = 0;
    for (const hop::StrideRow& r : data.strides)
      n += (r.terrain == p.run.terrain && r.foot == p.run.foot && r.variant == p.run.variant) ? 1 : 0;
    expected += n - 1;
  }
  CHECK(points == expected);
}

TEST_CASE("report: chart helpers give nice ticks and stable numbers", "[report]") {
  std::vector<double> t = hop::nice_ticks(0, 0.37, 8);
  REQUIRE(t.size() >= 4);
  CHECK(t.front() == 0);
  CHECK(t[1] - t[0] == Approx(0.05).epsilon(1e-12));
  CHECK(t.back() <= 0.37 + 1e-12);
  // a range just under a 5-step still gets at least 3 ticks
  CHECK(hop::nice_ticks(1.12, 1.98, 4).size() >= 3);
  CHECK(hop::covering_ticks(0.03, 0.97, 5).front() <= 0.03);
  CHECK(hop::covering_ticks(0.03, 0.97, 5).back() >= 0.97);
  CHECK(hop::fmt_fixed(-0.0001, 2) == "0.00");
  CHECK(hop::fmt_fixed(NAN, 2) == "\xE2\x80\x93");
  CHECK(hop::fmt_sig(0.012345, 3) == "0.0123");
  CHECK(hop::fmt_sig(1234.6, 3) == "1235");
  // feet keep their colours everywhere and differ from each other
  CHECK(hop::foot_colour("A") != hop::foot_colour("B"));
  CHECK(hop::foot_colour("B") != hop::foot_colour("C"));
}

