// report_test.cpp: `hopbench report` options and partial reports (docs/report.md): --out,
// --strobes, what it prints, and a page of an unfinished batch — stopped or still running — read
// from its journal without writing anything of the batch's and without holding its lock.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <regex>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "batch/output.h"
#include "config/config.h"
#include "tests/cli/cli_util.h"
#include "util/files.h"

using namespace hoptest;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l + "\n");
  return out;
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// An unfinished batch in `dir`, as a batch stopped after its first `done` runs leaves it: the
// config, the terrains, and a journal of those runs (from the finished batch `full`).
void make_unfinished(const std::string& full, const std::string& dir, int done) {
  REQUIRE(std::system(("mkdir -p '" + dir + "' && cp -r '" + full + "/config.toml' '" + full + "/terrains.csv' '" +
                       full + "/terrains' '" + dir + "/'")
                          .c_str()) == 0);
  const std::string journal = dir + "/journal.log";
  hop::Journal::create(journal, "run", hop::config_hash(hop::load_config(full + "/config.toml")), "1/1");
  hop::Journal j(journal);
  const std::string manifest = read_text(full + "/manifest.json");
  const std::string field = "\"terrain_set_hash\": \"";
  REQUIRE(manifest.find(field) != std::string::npos);
  j.set_terrain_set_hash(manifest.substr(manifest.find(field) + field.size(), 16));  // the batch's terrains
  const std::vector<std::string> runs = lines_of(read_text(full + "/runs.csv"));
  const std::vector<std::string> strides = lines_of(read_text(full + "/strides.csv"));
  const std::vector<std::string> events = lines_of(read_text(full + "/events.csv"));
  for (int i = 0; i < done; ++i) {
    hop::JournalEntry e;
    e.runs_line = runs.at(static_cast<std::size_t>(i) + 1);
    // terrain, class, foot, variant of runs.csv; strides and events start with terrain, foot, variant
    std::vector<std::string> cell;
    std::istringstream in(e.runs_line);
    for (std::string c; std::getline(in, c, ',') && cell.size() < 4;) cell.push_back(c);
    const std::string key = cell[0] + "," + cell[2] + "," + cell[3] + ",";
    for (std::size_t k = 1; k < strides.size(); ++k)
      if (strides[k].rfind(key, 0) == 0) e.stride_lines.push_back(strides[k]);
    for (std::size_t k = 1; k < events.size(); ++k)
      if (events[k].rfind(key, 0) == 0) e.event_lines.push_back(events[k]);
    j.append(i, e);
  }
}

// every file of a folder with its bytes, for "nothing changed"
std::string snapshot(const std::string& dir) {
  std::string out;
  run_command("cd '" + dir + "' && find . -type f ! -name report-partial.html | sort | xargs md5sum", &out);
  return out;
}

}  // namespace

TEST_CASE("cli: report of a finished batch prints what it wrote, with --out and --strobes", "[cli][report]") {
  TempDir d;
  std::string out;
  REQUIRE(hopbench_in(d.path, "run --terrains 2 --feet A,B --duration 2 --out b", &out) == 0);
  std::string err;
  REQUIRE(hopbench_split(d.path, "report b --strobes 0", &out, &err) == 0);
  CHECK_THAT(out, Catch::Contains("report of b (4 runs)") && Catch::Contains("-> b/report.html"));
  CHECK(count_of(read_text(d.file("b/report.html")), "<figure class=\"strobe-pic\">") == 0);
  REQUIRE(hopbench_split(d.path, "report b --strobes 2 --out page.html", &out, &err) == 0);
  CHECK_THAT(out, Catch::Contains("-> page.html"));
  CHECK(count_of(read_text(d.file("page.html")), "<figure class=\"strobe-pic\">") == 2);
  CHECK(read_text(d.file("page.html")).find("Partial report") == std::string::npos);
  // --out sends the page there: DIR/report.html is the one --strobes 0 wrote
  CHECK(count_of(read_text(d.file("b/report.html")), "<figure class=\"strobe-pic\">") == 0);
  // bad options: exit 2, nothing written
  CHECK(hopbench_in(d.path, "report b --strobes 101", &out) == 2);
  CHECK(hopbench_in(d.path, "report b --out no/such/folder/p.html", &out) == 2);
  CHECK_THAT(out, Catch::Contains("--out"));
}

TEST_CASE("cli: report of a stopped batch is a page of its finished runs, marked partial", "[cli][report]") {
  TempDir d;
  std::string out, err;
  REQUIRE(hopbench_in(d.path, "run --terrains 3 --feet A,B --duration 2 --out full", &out) == 0);
  make_unfinished(d.file("full"), d.file("p"), 2);
  const std::string before = snapshot(d.file("p"));
  REQUIRE(hopbench_split(d.path, "report p --strobes 1", &out, &err) == 0);
  INFO(err);
  CHECK_THAT(out, Catch::Contains("partial report of p (2 of 6 runs done, the batch was stopped) -> "
                                  "p/report-partial.html"));
  const std::string page = read_text(d.file("p/report-partial.html"));
  CHECK_THAT(page, Catch::Contains("Partial report: 2 of 6 runs done"));
  CHECK_THAT(page, Catch::Contains("2 runs on 1 terrains"));
  CHECK(count_of(page, "<figure class=\"strobe-pic\">") == 1);
  // nothing of the batch's is written or changed: a resume finishes it as if no report had run
  CHECK(snapshot(d.file("p")) == before);
  CHECK(path_kind_missing(d.file("p/runs.csv")));
  CHECK(path_kind_missing(d.file("p/report.html")));
  CHECK(path_kind_missing(d.file("p/.hopbench.lock")));
  REQUIRE(hopbench_in(d.path, "run p/config.toml --out p --resume", &out) == 0);
  CHECK(read_text(d.file("p/runs.csv")) == read_text(d.file("full/runs.csv")));
  // finished now: the full report
  REQUIRE(hopbench_split(d.path, "report p --strobes 0", &out, &err) == 0);
  CHECK_THAT(out, Catch::Contains("report of p (6 runs)"));
  CHECK(read_text(d.file("p/report.html")).find("Partial report") == std::string::npos);
}

TEST_CASE("cli: report of a running batch neither waits for nor blocks it, nor cuts its journal", "[cli][report]") {
  TempDir d;
  std::string out, err;
  REQUIRE(hopbench_in(d.path, "run --terrains 2 --feet A --duration 2 --out full", &out) == 0);
  make_unfinished(d.file("full"), d.file("p"), 1);
  // a record being written right now: a torn tail, which a reader must leave alone
  {
    std::ofstream j(d.file("p/journal.log"), std::ios::app | std::ios::binary);
    j << "@run 1 0 0 400 0123456789abcdef\n0,flat,A,ba";
  }
  const std::string journal = read_text(d.file("p/journal.log"));
  hop::DirLock writer(d.file("p"));  // the batch's own process holds its folder
  REQUIRE(hopbench_split(d.path, "report p --strobes 0 --out partial.html", &out, &err) == 0);
  INFO(err);
  CHECK_THAT(out, Catch::Contains("(1 of 2 runs done, the batch is running) -> partial.html"));
  CHECK_THAT(read_text(d.file("partial.html")),
             Catch::Contains("Partial report: 1 of 2 runs done (the batch was running"));
  CHECK(read_text(d.file("p/journal.log")) == journal);  // the torn record is still there, for its writer
  // the writer's lock was never taken from it: another writer is still refused
  CHECK(hopbench_in(d.path, "run p/config.toml --out p --resume", &out) == 2);
  CHECK_THAT(out, Catch::Contains("in use by another hopbench"));
}

TEST_CASE("cli: the report's peak memory is the manifest's, with the same name", "[cli][report]") {
  TempDir d;
  std::string out;
  REQUIRE(hopbench_in(d.path, "run --terrains 1 --feet A --duration 2 --out b", &out) == 0);
  const std::string manifest = read_text(d.file("b/manifest.json"));
  const std::smatch m = [&] {
    std::smatch s;
    std::regex_search(manifest, s, std::regex("\"runs_peak_rss_mb\": ([0-9.]+)"));
    return s;
  }();
  REQUIRE(m.size() == 2);
  const std::string page = read_text(d.file("b/report.html"));
  std::smatch p;
  REQUIRE(std::regex_search(page, p, std::regex("peak memory of the runs \\(MB\\)</dt><dd>([0-9.]+)<")));
  // four significant digits on the page
  CHECK(std::fabs(std::stod(p[1]) - std::stod(m[1])) <= 5e-4 * std::stod(m[1]));
  CHECK(page.find(">peak memory (MB)<") == std::string::npos);  // the process's peak is not the page's to know
}

TEST_CASE("cli: report --set re-reads a finished batch as a batch run with those values reads it", "[cli][report]") {
  TempDir d;
  std::string out, err;
  const std::string batch = "run --terrains 6 --feet A,B --duration 12";
  REQUIRE(hopbench_in(d.path, batch + " --out b", &out) == 0);
  const std::string runs_before = read_text(d.file("b/runs.csv"));
  const std::string sets = " --set eval.stride_min_n=20 --set batch.boundary_fit=posterior";
  REQUIRE(hopbench_split(d.path, "report b --strobes 0" + sets, &out, &err) == 0);
  INFO(out << err);
  CHECK_THAT(out, Catch::Contains("rewrote config.toml (batch.boundary_fit \"auto\" -> \"posterior\", "
                                  "eval.stride_min_n 10 -> 20), runs.csv"));
  CHECK(read_text(d.file("b/runs.csv")) != runs_before);  // stride metrics of runs of 10-19 strides dropped
  // the same files as a batch that ran with those values from the start, and its config hash
  REQUIRE(hopbench_in(d.path, batch + sets + " --out c", &out) == 0);
  for (const char* f : {"config.toml", "runs.csv", "summary.csv", "comparisons.csv", "boundaries.csv",
                        "boundary_comparisons.csv"}) {
    INFO(f);
    CHECK(read_text(d.file(std::string("b/") + f)) == read_text(d.file(std::string("c/") + f)));
  }
  CHECK_THAT(read_text(d.file("b/boundaries.csv")), Catch::Contains(",psi\n"));
  auto hash_of = [&](const std::string& dir) {
    const std::string m = read_text(d.file(dir + "/manifest.json")), key = "\"config_hash\": \"";
    return m.substr(m.find(key) + key.size(), 16);
  };
  CHECK(hash_of("b") == hash_of("c"));
  // the batch is what its manifest claims, and compare reads it by its new reading
  REQUIRE(hopbench_in(d.path, "verify b", &out) == 0);
  REQUIRE(hopbench_in(d.path, "compare c b", &out) == 0);
  CHECK_THAT(out, Catch::Contains("posterior boundaries (batch.boundary_fit)"));
}

TEST_CASE("cli: report --set refuses a key applied while the runs were made, in any of its names", "[cli][report]") {
  TempDir d;
  std::string out, err;
  REQUIRE(hopbench_in(d.path, "run --terrains 2 --feet A --duration 2 --out b", &out) == 0);
  const std::string before = snapshot(d.file("b"));
  for (const std::string set : {"controller.friction_estimate=0.5", "eval.slip_speed=0.1",
                                "eval.max_tilt_deg=30" /* sim.max_tilt_deg by its old name */}) {
    INFO(set);
    CHECK(hopbench_split(d.path, "report b --set eval.chaos_alpha=0.01 --set " + set, &out, &err) == 2);
    CHECK_THAT(err, Catch::Contains("was applied while the runs were made") &&
                        Catch::Contains("report --set takes only the keys that read the runs: batch.boundary_fit") &&
                        Catch::Contains("nothing was written"));
  }
  CHECK(hopbench_split(d.path, "report b --set eval.chaos_alpha=2", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("eval.chaos_alpha") && Catch::Contains("out of range"));
  CHECK(hopbench_split(d.path, "report b --set eval.no_such_key=1", &out, &err) == 2);
  CHECK(snapshot(d.file("b")) == before);
  // an unfinished batch: its partial page reads the batch as it is
  make_unfinished(d.file("b"), d.file("p"), 1);
  CHECK(hopbench_split(d.path, "report p --set eval.chaos_alpha=0.01", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("unfinished batch"));
  CHECK(path_kind_missing(d.file("p/report-partial.html")));
  // config.toml edited by hand is refused, with the way to do it instead
  REQUIRE(std::system(("sed -i 's/^chaos_alpha = 0.05/chaos_alpha = 0.01/' '" + d.file("b/config.toml") + "'").c_str()) ==
          0);
  CHECK(hopbench_split(d.path, "report b", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("config.toml is not the one manifest.json names") &&
                      Catch::Contains("--set KEY=VALUE"));
}
