// boundary_fit_test.cpp: batch.boundary_fit — a grid batch whose failure boundaries are the
// posterior's (eval/psi.h) instead of the logistic fit: the same runs, psi rows in boundaries.csv,
// the report's text, refusals, and compare's d50 from the two posteriors.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <string>

#include "eval/boundary.h"
#include "eval/csv.h"
#include "eval/psi.h"
#include "eval/schema.h"
#include "eval/summary.h"
#include "tests/batch/adaptive_config.h"
#include "tests/test_util.h"

using namespace hoptest;

namespace {

// a grid batch of 12 terrains, two feet, short runs
std::string grid_config(const TempDir& d) {
  const std::string path = d.file("g.toml");
  write_text(path, "[batch]\nseed = 3\nterrains = 12\nduration_s = 5.0\nfeet = [\"A\", \"C\"]\n");
  return path;
}

// boundary_comparisons.csv of a batch read by the posterior: method psi, and every d50_a, d50_b is
// boundaries.csv's d50 of that label and class (one fact, the same in both files)
void check_comparisons_hold_boundaries(const std::string& dir) {
  std::map<std::string, double> d50;  // "FOOT/VARIANT|class"
  for (const hop::BoundaryRow& b : hop::read_boundaries_csv(dir + "/boundaries.csv"))
    d50[hop::run_label(b.foot, b.variant) + "|" + b.terrain_class] = b.d50;
  const std::vector<hop::D50ComparisonRow> rows = hop::read_boundary_comparisons_csv(dir + "/boundary_comparisons.csv");
  REQUIRE_FALSE(rows.empty());
  int differences = 0;
  for (const hop::D50ComparisonRow& r : rows) {
    INFO(r.a << " " << r.b << " " << r.terrain_class);
    CHECK(r.method == "psi");
    const double a = d50.at(r.a + "|" + r.terrain_class), b = d50.at(r.b + "|" + r.terrain_class);
    CHECK((r.d50_a == a || (std::isnan(r.d50_a) && std::isnan(a))));
    CHECK((r.d50_b == b || (std::isnan(r.d50_b) && std::isnan(b))));
    if (!std::isfinite(r.diff)) continue;
    ++differences;
    CHECK(r.diff_low <= r.diff_high);
  }
  CHECK(differences > 0);
}

}  // namespace

TEST_CASE("boundary fit: posterior on a grid batch writes psi boundaries of the same runs; auto keeps the logistic",
          "[cli][boundary_fit]") {
  TempDir d;
  const std::string cfg = grid_config(d);
  REQUIRE(run_hopbench("run " + cfg + " --progress never --out " + d.file("auto")) == 0);
  REQUIRE(run_hopbench("run " + cfg + " --set batch.boundary_fit=posterior --progress never --out " + d.file("post")) ==
          0);
  // the fit changes what is read from the runs, not the runs
  REQUIRE(first_differing_file(d.file("auto"), d.file("post"),
                               {"runs.csv", "strides.csv", "events.csv", "summary.csv", "terrains.csv"}) == "");
  const std::string logistic = read_text(d.file("auto") + "/boundaries.csv");
  const std::string psi = read_text(d.file("post") + "/boundaries.csv");
  CHECK_THAT(logistic, Catch::Contains(",logistic\n") && !Catch::Contains(",psi\n"));
  // every row is the posterior's of the batch's own runs, as eval/psi.h computes it
  std::string expected = hop::boundaries_csv_header();
  for (const hop::BoundaryRow& r :
       hop::compute_psi_boundaries(hop::read_runs_csv(d.file("post") + "/runs.csv"), hop::PsiGrid{}))
    expected += hop::format_csv(r);
  CHECK(psi == expected);
  CHECK_THAT(psi, Catch::Contains(",psi\n") && !Catch::Contains(",logistic\n"));
  // the designs' differences read as the boundaries are: each row's d50 those of boundaries.csv
  CHECK_THAT(read_text(d.file("auto") + "/boundary_comparisons.csv"),
             Catch::Contains(",logistic\n") && !Catch::Contains(",psi\n"));
  check_comparisons_hold_boundaries(d.file("post"));
  // the batch is what its manifest claims, and the report says which method it shows
  std::string out;
  CHECK(run_hopbench("verify " + d.file("post"), &out) == 0);
  REQUIRE(run_hopbench("report " + d.file("post"), &out) == 0);
  const std::string html = read_text(d.file("post") + "/report.html");
  CHECK_THAT(html, Catch::Contains("batch.boundary_fit = &quot;posterior&quot;") ||
                       Catch::Contains("batch.boundary_fit = \"posterior\""));
  CHECK(read_text(d.file("post") + "/boundaries.csv") == psi);
  // the page shows the designs' differences from boundary_comparisons.csv, read as the boundaries
  CHECK_THAT(html, Catch::Contains("d50 differences between designs") &&
                       Catch::Contains("the interval of their difference unpaired"));
  // an unknown method is refused, naming the key, before anything is written
  CHECK(run_hopbench("run " + cfg + " --set batch.boundary_fit=bayes --progress never --out " + d.file("bad"), &out) ==
        2);
  CHECK_THAT(out, Catch::Contains("batch.boundary_fit"));
  CHECK(read_text(d.file("bad") + "/runs.csv").empty());
}

TEST_CASE("boundary fit: compare of posterior grid batches pairs fall rates on the terrain set, d50 unpaired",
          "[cli][boundary_fit][compare]") {
  TempDir d;
  const std::string cfg = grid_config(d);
  const std::string post = " --set batch.boundary_fit=posterior --progress never --out ";
  REQUIRE(run_hopbench("run " + cfg + post + d.file("a")) == 0);
  REQUIRE(run_hopbench("run " + cfg + " --set batch.jitter=0.001" + post + d.file("j")) == 0);
  REQUIRE(run_hopbench("run " + cfg + " --progress never --out " + d.file("l")) == 0);
  std::string out;
  CHECK(run_hopbench("compare " + d.file("a") + " " + d.file("j") + " --out-boundaries " + d.file("b.csv"), &out) == 0);
  CHECK_THAT(out, Catch::Contains("posterior boundaries (batch.boundary_fit)") && Catch::Contains("unpaired"));
  // every row with a difference carries the Holm-adjusted tail that decides its verdict
  int tested = 0;
  for (const hop::BoundaryRegressionRow& r : hop::read_boundary_regression_csv(d.file("b.csv"))) {
    INFO(r.foot << " " << r.terrain_class);
    CHECK_THAT(r.note, Catch::EndsWith("unpaired"));
    if (!std::isfinite(r.diff)) {
      CHECK(std::isnan(r.p_holm));
      continue;
    }
    ++tested;
    CHECK((r.p_holm >= 0 && r.p_holm <= 1));
    // compare's defaults: --alpha 0.05 (eval.alpha), --margin-d 0.05
    const std::string verdict = r.p_holm < 0.05 && r.diff < -0.05  ? "regression"
                                : r.p_holm < 0.05 && r.diff > 0.05 ? "improvement"
                                                                   : "no_difference";
    CHECK(r.verdict == verdict);
  }
  CHECK(tested > 0);
  // one side posterior is enough: the logistic batch's d50 are read by the posterior too
  CHECK(run_hopbench("compare " + d.file("l") + " " + d.file("a"), &out) == 0);
  CHECK_THAT(out, Catch::Contains("posterior boundaries (batch.boundary_fit)"));
  // two logistic batches keep the paired bootstrap of the logistic fit
  CHECK(run_hopbench("compare " + d.file("l") + " " + d.file("l"), &out) == 0);
  CHECK_THAT(out, !Catch::Contains("posterior boundaries") && !Catch::Contains("unpaired"));
}

TEST_CASE("boundary fit: a batch made before the key existed verifies and compares as it is",
          "[cli][boundary_fit][verify]") {
  // tests/data/batch-e897b03: written by hopbench e897b03, whose config.toml has no batch.boundary_fit
  const std::string old = std::string(HOPBENCH_SOURCE_DIR) + "/tests/data/batch-e897b03";
  REQUIRE(read_text(old + "/config.toml").find("boundary_fit") == std::string::npos);
  std::string out;
  CHECK(run_hopbench("verify " + old, &out) == 0);
  // last night's batch of an older hopbench against tonight's of the same config
  TempDir d;
  REQUIRE(run_hopbench("run " + old + ".toml --progress never --out " + d.file("new")) == 0);
  for (const std::string& args : {old + " " + d.file("new"), d.file("new") + " " + old}) {
    INFO(args);
    const int rc = run_hopbench("compare " + args, &out);
    CHECK((rc == 0 || rc == 1));
    CHECK_THAT(out, !Catch::Contains("manifest.json claims") && Catch::Contains("all"));
  }
  // the fixture still catches a changed value
  TempDir e;
  REQUIRE(run_command("cp -r '" + old + "' '" + e.file("b") + "'") == 0);
  std::string toml = read_text(e.file("b") + "/config.toml");
  toml.replace(toml.find("sampler = \"grid\""), 16, "sampler = \"adaptive\"");
  write_text(e.file("b") + "/config.toml", toml);
  CHECK(run_hopbench("verify " + e.file("b"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("config.toml is not the one manifest.json names"));
}

TEST_CASE("boundary fit: an adaptive batch's boundary_comparisons.csv holds the d50 of its boundaries.csv",
          "[cli][boundary_fit][adaptive]") {
  TempDir d;
  REQUIRE(run_hopbench("run " + adaptive_config(d) + " --progress never --out " + d.file("a")) == 0);
  check_comparisons_hold_boundaries(d.file("a"));
}

TEST_CASE("boundary fit: report of an older batch records today's layout of each file it rewrote",
          "[cli][boundary_fit][report]") {
  // batch-e897b03's boundary_comparisons.csv is of layout 1 (no method column)
  const std::string old = std::string(HOPBENCH_SOURCE_DIR) + "/tests/data/batch-e897b03";
  TempDir d;
  REQUIRE(run_command("cp -r '" + old + "' '" + d.file("b") + "'") == 0);
  REQUIRE(read_text(d.file("b") + "/boundary_comparisons.csv").find(",method") == std::string::npos);
  const nlohmann::json before = nlohmann::json::parse(read_text(d.file("b") + "/manifest.json"))["csv_schema"];
  REQUIRE(before["boundary_comparisons.csv"] == 1);
  std::string out;
  REQUIRE(run_hopbench("report " + d.file("b"), &out) == 0);
  CHECK_THAT(read_text(d.file("b") + "/boundary_comparisons.csv"), Catch::StartsWith(hop::boundary_comparisons_csv_header()));
  const nlohmann::json after = nlohmann::json::parse(read_text(d.file("b") + "/manifest.json"))["csv_schema"];
  for (const char* f : {"runs.csv", "summary.csv", "comparisons.csv", "boundaries.csv", "boundary_comparisons.csv"})
    CHECK(after[f] == hop::csv_schema_version(f));
  // what report does not rewrite keeps the layout it was written in
  for (const char* f : {"terrains.csv", "strides.csv", "events.csv"}) CHECK(after[f] == before[f]);
  CHECK(run_hopbench("verify " + d.file("b"), &out) == 0);
}
