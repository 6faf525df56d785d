// report_bounds_test.cpp: report.html stays bounded whatever the batch (bad input: 1000
// variants wrote a 173 MB page): the per-variant charts and tables, the comparisons and the fall
// sites are capped, and the page says what it left out.
#include <catch2/catch.hpp>

#include <string>

#include "eval/summary.h"
#include "report/report_html.h"

using namespace hop;

namespace {

int count_of(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

RunRow run(int terrain, const std::string& foot, const std::string& variant, bool fell) {
  RunRow r;
  r.terrain = terrain;
  r.terrain_class = terrain % 2 ? "hills" : "rough";
  r.foot = foot;
  r.variant = variant;
  r.outcome = fell ? Outcome::fell : Outcome::completed;
  r.fall_cause = fell ? FallCause::tilt : FallCause::none;
  r.fall_time_s = fell ? 5 : NAN;
  r.fall_x_m = fell ? 4 : NAN;
  r.sim_time_s = fell ? 5 : 40;
  r.distance_m = 10;
  r.hops = 20;
  r.peak_force_bw = 3;
  return r;
}

}  // namespace

TEST_CASE("report: a batch of 1000 variants gives a bounded page that says what it left out", "[report]") {
  ReportData d;
  for (int t = 0; t < 4; ++t)
    for (const char* f : {"A", "B", "C"})
      for (int v = 0; v < 1000; ++v) d.runs.push_back(run(t, f, "v" + std::to_string(v), (t + v) % 4 == 0));
  d.summary = summarize(d.runs);
  d.comparisons = compare_pairs(d.runs, 0.05);
  for (int i = 0; i < 5000; ++i) d.fall_sites.push_back(FallSite{i % 4, "hills", "A", "v1", "tilt", 4.0, 1.0, 0.9});
  d.config_toml = std::string(400 * 1024, 'x');
  const std::string html = report_html(d);
  INFO("page of " << html.size() << " bytes");
  CHECK(html.size() < 3'000'000);
  CHECK(html.find("The per-variant charts and tables show the first 12 of the 1000 variants") != std::string::npos);
  CHECK(html.find("v00 and 980 more") == std::string::npos);
  CHECK(html.find("v19 and 980 more") != std::string::npos);
  CHECK(html.find("each variant is compared with the first variant") != std::string::npos);
  CHECK(html.find("The 200 rows of smallest p Holm of ") != std::string::npos);
  CHECK(count_of(html, "<td class=\"verdict") <= 2 * 200);
  CHECK(html.find("The first 2000 of 5000 falls (runs.csv order) are drawn.") != std::string::npos);
  CHECK(html.find("[... the rest is in config.toml]") != std::string::npos);
  // the charts: 3 feet x 12 variants, not 3000 labels
  CHECK(html.find("A/v11") != std::string::npos);
  CHECK(html.find("<tr><td>A/v11</td><td>4</td>") != std::string::npos);  // health table
  CHECK(html.find("<tr><td>A/v12</td><td>4</td>") == std::string::npos);
}

TEST_CASE("report: a small batch is shown whole, with no note of anything left out", "[report]") {
  ReportData d;
  for (int t = 0; t < 4; ++t)
    for (const char* f : {"A", "B"})
      for (int v = 0; v < 3; ++v) d.runs.push_back(run(t, f, "v" + std::to_string(v), (t + v) % 3 == 0));
  d.summary = summarize(d.runs);
  d.comparisons = compare_pairs(d.runs, 0.05);
  const std::string html = report_html(d);
  CHECK(html.find("show the first") == std::string::npos);
  CHECK(html.find("rows of smallest p Holm") == std::string::npos);
  CHECK(html.find("each variant is compared with the first variant") == std::string::npos);
  CHECK(count_of(html, "<td class=\"verdict") == 15 * 3);  // 6 labels: 15 pairs x (all, hills, rough)
}
