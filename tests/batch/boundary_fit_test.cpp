// boundary_fit_test.cpp: batch.boundary_fit — a grid batch whose failure boundaries are the
// posterior's (eval/psi.h) instead of the logistic fit: the same runs, psi rows in boundaries.csv,
// the report's text, refusals, and compare's d50 from the two posteriors.
#include <catch2/catch.hpp>

#include <string>

#include "eval/boundary.h"
#include "eval/csv.h"
#include "eval/psi.h"
#include "tests/test_util.h"

using namespace hoptest;

namespace {

// a grid batch of 12 terrains, two feet, short runs
std::string grid_config(const TempDir& d) {
  const std::string path = d.file("g.toml");
  write_text(path, "[batch]\nseed = 3\nterrains = 12\nduration_s = 5.0\nfeet = [\"A\", \"C\"]\n");
  return path;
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
  // the batch is what its manifest claims, and the report says which method it shows
  std::string out;
  CHECK(run_hopbench("verify " + d.file("post"), &out) == 0);
  REQUIRE(run_hopbench("report " + d.file("post"), &out) == 0);
  const std::string html = read_text(d.file("post") + "/report.html");
  CHECK_THAT(html, Catch::Contains("batch.boundary_fit = &quot;posterior&quot;") ||
                       Catch::Contains("batch.boundary_fit = \"posterior\""));
  CHECK(read_text(d.file("post") + "/boundaries.csv") == psi);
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
  const std::string rows = read_text(d.file("b.csv"));
  CHECK_THAT(rows, Catch::Contains(",unpaired\n"));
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
