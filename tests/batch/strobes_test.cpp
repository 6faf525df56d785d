// strobes_test.cpp: the strobe pictures of report.html, re-simulated by the batch layer, and
// write_report, which hands them to the report.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "batch/batch_files.h"
#include "config/config.h"
#include "report/report_html.h"
#include "report/strobe_svg.h"
#include "sim/simulation.h"
#include "tests/report/browser/report_sample.h"
#include "tests/test_util.h"

using hoptest::TempDir;

namespace {

int count_of(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

}  // namespace

TEST_CASE("batch: write_report writes the page, and notes runs it cannot re-simulate", "[batch]") {
  TempDir d;
  hoptest::write_sample_batch(d.path);  // no config.toml: the strobe runs cannot be re-simulated
  hop::write_report(d.path);
  std::string html = hoptest::read_text(d.file("report.html"));
  REQUIRE(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(html.find("cannot re-simulate") != std::string::npos);
  CHECK(count_of(html, "<figure class=\"strobe-pic\">") == 6);
  // nothing left behind by the atomic write
  std::string listing;
  hoptest::run_command("ls -a '" + d.path + "'", &listing);
  CHECK(listing.find(".tmp") == std::string::npos);
}

TEST_CASE("batch: strobe pictures re-simulate a run of the batch's config", "[batch]") {
  TempDir d;
  hop::Config cfg = hop::default_config();
  cfg.batch.terrains = 1;
  cfg.batch.duration_s = 3.0;
  cfg.batch.feet = {"A"};
  hoptest::write_text(d.file("config.toml"), hop::to_toml(cfg));
  hop::RunRow r;
  r.terrain = 0;
  r.terrain_class = "hills";
  r.foot = "A";
  r.variant = "base";
  r.outcome = hop::Outcome::completed;
  r.fall_time_s = NAN;
  r.fall_x_m = NAN;
  r.sim_time_s = 3.0;
  hop::ReportOptions opt;
  opt.strobe_runs = 1;
  opt.strobe_window_s = 2.0;
  std::vector<hop::StrobePicture> p = hop::strobe_pictures(d.path, {r}, opt);
  REQUIRE(p.size() == 1);
  CHECK(p[0].caption.find("T0000") != std::string::npos);
  CHECK(p[0].caption.find("foot A") != std::string::npos);
  REQUIRE(p[0].svg.find("<svg") != std::string::npos);
  CHECK(p[0].note.find("0.00 s to ") == 0);  // a window from the start
  // a run the config does not have gets a note, not a picture
  r.variant = "nope";
  p = hop::strobe_pictures(d.path, {r}, opt);
  REQUIRE(p.size() == 1);
  CHECK(p[0].svg.empty());
  CHECK(p[0].note.find("not in this batch") != std::string::npos);
}

TEST_CASE("batch: a simulated run's strobe picture draws the arm once per 50 ms frame", "[batch]") {
  hop::ode_init_process();
  hop::ode_init_thread();
  hop::Terrain t;
  t.terrain_class = "flat";
  hop::Segment seg;
  seg.x0 = -5;
  seg.x1 = 30;
  seg.material.mu_s = 0.9;
  seg.material.mu_k = 0.7;
  t.segments.push_back(seg);
  t.start_x = 0;
  hop::Config c = hop::default_config();
  c.batch.duration_s = 3;
  c.sim.flight_dt = 0.005;  // flight steps that end on the 10 ms grid of the trace
  hop::RunOptions o;
  o.trace_period_s = 0.01;
  const hop::RunResult r = hop::simulate_run(t, hop::sim_setup(c, hop::Foot::B), o);
  REQUIRE(r.trace.size() == 301);
  const std::string svg = hop::strobe_svg(t, r.trace, 0.05, "B on clay");
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  // one arm line per strobe frame (3 s / 50 ms)
  const int lines = count_of(svg, "stroke-width=\"2\"/>");
  CHECK(lines >= 59);
  CHECK(lines <= 61);
}
