// replay_test.cpp: replay of the batch's run against a new run (docs/replay.md), the trace's own
// period --trace-ms and its documented columns (item 9).
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "eval/trace.h"
#include "tests/cli/cli_util.h"

using namespace hoptest;

namespace {

const std::string kCrest = std::string(HOPBENCH_SOURCE_DIR) + "/data/terrains/crest-10deg.csv";

// the `t` column of a trace CSV
std::vector<double> trace_times(const std::string& csv) {
  std::vector<double> t;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) t.push_back(std::stod(line.substr(0, line.find(','))));
  return t;
}

// the column names of the first table in `section` of a markdown file (first cell, in backticks)
std::vector<std::string> documented_columns(const std::string& md, const std::string& section) {
  std::vector<std::string> cols;
  std::size_t at = md.find("\n## " + section);
  if (at == std::string::npos) return cols;
  std::istringstream in(md.substr(at + 1));
  std::string line;
  std::getline(in, line);  // the heading
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) break;
    if (line.rfind("| `", 0) == 0) {
      in_table = true;
      cols.push_back(line.substr(3, line.find('`', 3) - 3));
    } else if (in_table && line.rfind("|", 0) != 0) {
      break;
    }
  }
  return cols;
}

}  // namespace

TEST_CASE("cli: replay of the batch's run says so, and a run the batch did not make needs --new-run", "[cli][replay]") {
  TempDir d;
  std::string out, err;
  REQUIRE(hopbench_in(d.path, "run --terrains 2 --feet A,B --duration 2 --out b", &out) == 0);
  const std::string runs = read_text(d.file("b/runs.csv"));

  // the batch's run: its row, and stderr says it is the row of runs.csv
  REQUIRE(hopbench_split(d.path, "replay b --terrain 1 --foot b", &out, &err) == 0);
  const std::string row = out.substr(out.find('\n') + 1);
  CHECK(row.rfind("1,", 0) == 0);
  CHECK(runs.find(row) != std::string::npos);
  CHECK_THAT(err, Catch::Contains("the batch's run, the same as its row of b/runs.csv"));

  // a foot the batch did not run: refused, naming the feet it ran; nothing written
  CHECK(hopbench_split(d.path, "replay b --terrain 1 --foot C --trace c.csv", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("foot C: the batch ran feet A, B") && Catch::Contains("--new-run"));
  CHECK(out.empty());
  CHECK(path_kind_missing(d.file("c.csv")));
  // ... unless --new-run says a new run is meant: then it never claims a row of runs.csv
  REQUIRE(hopbench_split(d.path, "replay b --terrain 1 --foot C --new-run --trace c.csv", &out, &err) == 0);
  CHECK_THAT(err, Catch::Contains("a new run (foot C: the batch ran feet A, B"));
  CHECK(err.find("the batch's run") == std::string::npos);
  CHECK(runs.find(out.substr(out.find('\n') + 1)) == std::string::npos);
  CHECK_FALSE(path_kind_missing(d.file("c.csv")));

  // --set changes the batch's run: the same
  CHECK(hopbench_split(d.path, "replay b --terrain 1 --foot A --set controller.anti_slip=false", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("--set changes the batch's run") && Catch::Contains("--new-run"));
  REQUIRE(hopbench_split(d.path, "replay b --terrain 1 --foot A --set controller.anti_slip=false --new-run", &out,
                         &err) == 0);
  CHECK_THAT(err, Catch::Contains("a new run (--set"));
  CHECK(err.find("the batch's run,") == std::string::npos);

  // a variant the batch does not have: the message lists those it has
  CHECK(hopbench_split(d.path, "replay b --terrain 1 --foot A --variant fast", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("--variant 'fast': no such variant in the batch (it has base)"));

  // a profile of one's own is always a new run
  REQUIRE(hopbench_split(d.path, "replay --terrain-file " + kCrest + " --foot A --set batch.duration_s=1", &out,
                         &err) == 0);
  CHECK_THAT(err, Catch::Contains("a new run (on --terrain-file"));
}

TEST_CASE("cli: replay of a run whose row another shard holds says which shard", "[cli][replay]") {
  TempDir d;
  std::string out, err;
  REQUIRE(hopbench_in(d.path, "run --terrains 2 --feet A --duration 1 --shard 1/2 --out s1", &out) == 0);
  // runs: terrain 0 (index 0, shard 1) and terrain 1 (index 1, shard 2)
  REQUIRE(hopbench_split(d.path, "replay s1 --terrain 0 --foot A", &out, &err) == 0);
  CHECK_THAT(err, Catch::Contains("the same as its row of s1/runs.csv"));
  REQUIRE(hopbench_split(d.path, "replay s1 --terrain 1 --foot A", &out, &err) == 0);
  CHECK_THAT(err, Catch::Contains("not one of shard 1/2") && Catch::Contains("shard 2/2's runs.csv"));
}

TEST_CASE("cli: replay's trace has its own period, --trace-ms", "[cli][replay][trace]") {
  TempDir d;
  std::string out;
  // flight steps of 5 ms end on the trace grids below (at the default 8 ms a row in flight stands for
  // the grid points its step passed, at the step's end); foot A, because C's toe settling onto its
  // rope in the first steps has a flight step taken back and halved, off the grid
  const std::string base = "replay --terrain-file " + kCrest + " --foot A --set batch.duration_s=3 --set sim.flight_dt=0.005 ";
  // default: the trace at the strobe period, as before --trace-ms
  REQUIRE(hopbench_in(d.path, base + "--strobe-ms 20 --trace t20.csv --svg s20.svg", &out) == 0);
  std::vector<double> t = trace_times(read_text(d.file("t20.csv")));
  REQUIRE(t.size() > 100);
  CHECK(t[1] - t[0] == Approx(0.02).margin(0.0011));
  CHECK(t.size() == Approx(3.0 / 0.02).margin(2));
  // a finer trace: its rows every 5 ms, the picture the same as without it
  REQUIRE(hopbench_in(d.path, base + "--strobe-ms 20 --trace-ms 5 --trace t5.csv --svg s5.svg", &out) == 0);
  t = trace_times(read_text(d.file("t5.csv")));
  CHECK(t.size() == Approx(3.0 / 0.005).margin(2));
  CHECK(t[1] - t[0] == Approx(0.005).margin(0.0011));
  CHECK(read_text(d.file("s5.svg")) == read_text(d.file("s20.svg")));
  // a coarser trace than the strobe: the rows of a trace at that period
  REQUIRE(hopbench_in(d.path, base + "--strobe-ms 10 --trace-ms 100 --trace t100.csv", &out) == 0);
  REQUIRE(hopbench_in(d.path, base + "--strobe-ms 100 --trace t100b.csv", &out) == 0);
  CHECK(read_text(d.file("t100.csv")) == read_text(d.file("t100b.csv")));
  CHECK(trace_times(read_text(d.file("t100.csv"))).size() == Approx(31).margin(1));
  // a bad period is refused before anything is written
  CHECK(hopbench_in(d.path, base + "--trace-ms -1 --trace bad.csv", &out) == 2);
  CHECK_THAT(out, Catch::Contains("--trace-ms must be positive"));
  CHECK(path_kind_missing(d.file("bad.csv")));
}

TEST_CASE("cli: every column of the trace is documented in docs/replay.md, in order", "[cli][replay][trace]") {
  std::ostringstream csv;
  hop::write_trace_csv(csv, {});
  std::string header = csv.str();
  REQUIRE(!header.empty());
  header.pop_back();  // '\n'
  std::vector<std::string> written;
  std::istringstream in(header);
  for (std::string c; std::getline(in, c, ',');) written.push_back(c);
  const std::vector<std::string> documented =
      documented_columns(read_text(std::string(HOPBENCH_SOURCE_DIR) + "/docs/replay.md"), "The trace CSV");
  CHECK(documented == written);
}
