// strobes_test.cpp: the strobe pictures of report.html, re-simulated by the batch layer, and
// write_report, which hands them to the report.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "batch/batch_files.h"
#include "config/config.h"
#include "report/report_html.h"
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
