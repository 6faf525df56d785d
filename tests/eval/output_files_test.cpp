// output_files_test.cpp: what the evaluator's files tell a reader — backward hops, the unit of
// events.csv value, the parts of comparison labels, the renamed discordant counts, schema versions
// (manifest and docs/schema.md), and reading the files of the previous version.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "eval/csv.h"
#include "eval/evaluate.h"
#include "eval/regression.h"
#include "eval/schema.h"
#include "eval/subsets.h"
#include "eval/summary.h"
#include "tests/eval/synthetic.h"

using namespace hop;

namespace {

const std::string kSource = HOPBENCH_SOURCE_DIR;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// a file in the build directory, removed at the end of the test
struct TempFile {
  std::string path;
  explicit TempFile(const std::string& name, const std::string& text)
      : path(std::string(HOPBENCH_BINARY_DIR) + "/eval_output_files_" + name) {
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempFile() { std::remove(path.c_str()); }
};

}  // namespace

TEST_CASE("output files: a stride that lands behind the last touchdown is a backward hop", "[eval]") {
  Terrain t = synth::flat_terrain();
  // forward, forward, back, forward, back (as a rocking hopper does), and one of exactly 0
  RunRecord rec = synth::hopping_run({0.8, 0.7, -0.4, 0.9, -1.1, 0.0, 0.6}, t);
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  REQUIRE(ev.strides.size() == 7);
  CHECK(ev.strides[2].length_m == Approx(-0.4).margin(1e-6));
  CHECK(ev.run.backward_hops == 2);  // zero is not backwards
  // `hopbench report` recomputes it from strides.csv alone
  RunRow again = ev.run;
  again.backward_hops = -1;
  recompute_stride_metrics(again, ev.strides, EvalParams{});
  CHECK(again.backward_hops == 2);
  // a stride shorter than the written precision is not backwards either
  RunRecord tiny = synth::hopping_run({0.8, -0.00004, 0.8}, t);
  CHECK(evaluate_run(tiny, t, EvalParams{}).run.backward_hops == 0);
}

TEST_CASE("output files: summary.csv counts backward hops per design, unknown stays unknown", "[eval]") {
  std::vector<RunRow> runs = {synth::run_row(0, "flat", "A", "base", "completed"),
                              synth::run_row(1, "hills", "A", "base", "fell"),
                              synth::run_row(2, "hills", "A", "base", "sim_error")};
  runs[0].backward_hops = 3, runs[1].backward_hops = 1, runs[2].backward_hops = 9;  // sim_error left out
  std::vector<SummaryRow> s = summarize(runs);
  const SummaryRow& all = s.back();
  REQUIRE(all.terrain_class == "all");
  CHECK(all.backward_hops == 4);
  CHECK(all.backward_hops_per_100_hops == Approx(100.0 * 4 / 80));
  runs[1].backward_hops = -1;  // a row of a batch written before the column
  const SummaryRow unknown = summarize(runs).back();
  CHECK(unknown.backward_hops == -1);
  CHECK(std::isnan(unknown.backward_hops_per_100_hops));
  CHECK(format_csv(unknown).substr(format_csv(unknown).size() - 3) == ",,\n");
}

TEST_CASE("output files: every event says the unit of its value", "[eval]") {
  for (const auto& [type, unit] : std::vector<std::pair<std::string, std::string>>{
           {"slip", "m"}, {"skid", "m"}, {"arm_touch", "s"}, {"torque_limit", "s"}, {"fall", "cause_code"},
           {"sim_error", "cause_code"}})
    CHECK(event_value_unit(type) == unit);
  CHECK(std::string(event_value_unit("nonsense")).empty());
  // an events.csv of the previous version (no unit column) is read, the unit derived from the type
  std::string old = events_csv_header();
  old.erase(old.rfind(",unit"));
  TempFile f("events_v2.csv", old + "\n1,A,base,2.0000,4.0000,3,slip,0.01000,\n1,A,base,9.5000,6.0000,5,fall,2.00000,tilt\n");
  std::vector<EventRow> rows = read_events_csv(f.path);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].unit == "m");
  CHECK(rows[1].unit == "cause_code");
  CHECK(rows[1].detail == "tilt");
  // a layout that never existed is still refused
  TempFile g("events_bad.csv", "terrain,foot,variant,t_s\n1,A,base,2.0000\n");
  CHECK_THROWS_WITH(read_events_csv(g.path), Catch::Contains(":1: header differs"));
}

TEST_CASE("output files: comparisons name the feet and variants as runs.csv does", "[eval]") {
  std::vector<RunRow> runs;
  for (int t = 0; t < 4; ++t)
    for (const char* foot : {"A", "C"})
      for (const char* variant : {"base", "k/008"})  // a variant name with a slash splits no label wrongly
        runs.push_back(synth::run_row(t, "hills", foot, variant, t % 2 ? "fell" : "completed"));
  for (const ComparisonRow& c : compare_pairs(runs, 0.05)) {
    CHECK(c.a == run_label(c.a_foot, c.a_variant));
    CHECK(c.b == run_label(c.b_foot, c.b_variant));
    CHECK((c.a_foot == "A" || c.a_foot == "C"));
    CHECK((c.b_variant == "base" || c.b_variant == "k/008"));
    CHECK(format_csv(parse_comparison_row(format_csv(c), "x")) == format_csv(c));
  }
}

TEST_CASE("output files: compare's discordant counts are named for what they count", "[eval]") {
  std::vector<RunRow> base, cand;
  for (int t = 0; t < 30; ++t) {
    base.push_back(synth::run_row(t, "hills", "A", "base", t < 3 ? "fell" : "completed"));
    cand.push_back(synth::run_row(t, "hills", "A", "base", t >= 1 && t < 12 ? "fell" : "completed"));
  }
  RegressionReport rep = compare_batches(base, cand, 0.05, 0.02);
  const RegressionRow& all = rep.rows.back();
  REQUIRE(all.terrain_class == "all");
  CHECK(all.base_only_falls == 1);   // terrain 0
  CHECK(all.cand_only_falls == 9);   // terrains 3..11
  const std::string h = regression_csv_header();
  CHECK(h.find(",base_only_falls,cand_only_falls,") != std::string::npos);
  CHECK(h.find(",b,") == std::string::npos);
  CHECK(format_regression_table(rep).find("base_only cand_only") != std::string::npos);
}

TEST_CASE("output files: compare reads last night's runs.csv, written before backward_hops", "[eval]") {
  // tests/data/nightly/runs.csv is the default batch as the previous version wrote it (schema 3)
  const std::string golden = kSource + "/tests/data/nightly/runs.csv";
  const std::string text = slurp(golden);
  REQUIRE(text.substr(0, text.find('\n')).find("backward_hops") == std::string::npos);
  std::vector<RunRow> old_rows = read_runs_csv(golden);
  REQUIRE(old_rows.size() == 360);
  for (const RunRow& r : old_rows) CHECK(r.backward_hops == -1);  // unknown, not 0
  // tonight's batch, the same runs written by this version (with the column)
  std::string now = runs_csv_header();
  for (RunRow r : old_rows) {
    r.backward_hops = 0;
    now += format_csv(r);
  }
  TempFile f("runs_v4.csv", now);
  std::vector<RunRow> new_rows = read_runs_csv(f.path);
  RegressionReport rep = compare_batches(old_rows, new_rows, 0.05, 0.02);
  CHECK_FALSE(rep.regression);
  for (const RegressionRow& r : rep.rows) CHECK(r.base_only_falls + r.cand_only_falls == 0);
  // the old file's rows are written back whole, the unknown count as an empty cell
  std::istringstream lines(text);
  std::string head, row;
  std::getline(lines, head);
  std::getline(lines, row);
  CHECK(format_csv(old_rows[0]) == row + ",,,,,\n");  // backward_hops, chaos_p and the cone columns unknown
  for (const RunRow& r : old_rows) CHECK(std::isnan(r.chaos_p));
  for (const RunRow& r : old_rows) CHECK(std::isnan(r.loaded_s));
  // and a runs.csv older than that (before version 3's columns) is still refused
  std::string older = text.substr(0, text.find(",difficulty")) + "\n";
  TempFile g("runs_v2.csv", older);
  CHECK_THROWS_WITH(read_runs_csv(g.path), Catch::Contains(":1: header differs"));
}

TEST_CASE("output files: every file family has a version, its columns are the written header", "[eval]") {
  const std::vector<CsvSchema>& all = csv_schemas();
  REQUIRE(all.size() >= 12);
  auto cols = [](std::string h) {
    h.pop_back();
    return h;
  };
  auto find = [&all](const std::string& file) -> const CsvSchema& {
    for (const CsvSchema& c : all)
      if (c.file == file) return c;
    FAIL("no schema for " << file);
    return all.front();
  };
  CHECK(find("runs.csv").columns == cols(runs_csv_header()));
  CHECK(find("events.csv").columns == cols(events_csv_header()));
  CHECK(find("strides.csv").columns == cols(strides_csv_header()));
  CHECK(find("summary.csv").columns == cols(summary_csv_header()));
  CHECK(find("comparisons.csv").columns == cols(comparisons_csv_header()));
  CHECK(find("regression.csv").columns == cols(regression_csv_header()));
  CHECK(find("subsets.csv").columns == cols(subsets_csv_header()));
  CHECK(find("terrains/T*.csv").columns == "x0,y0,x1,y1,mu_s,mu_k,restitution,stiffness,damping");
  for (const CsvSchema& c : all) {
    INFO(c.file);
    CHECK(c.version >= 1);
    CHECK(static_cast<int>(c.history.size()) == c.version);  // one line per version
    CHECK(c.history.back().rfind(std::to_string(c.version) + ": ", 0) == 0);
    CHECK(csv_schema_version(c.file) == c.version);
  }
  CHECK(csv_schema_version("runs.csv") == 6);
  CHECK(csv_schema_version("events.csv") == 3);
  CHECK(csv_schema_version("no_such.csv") == 0);
}

TEST_CASE("output files: docs/schema.md holds the generated table", "[eval]") {
  const std::string doc = slurp(kSource + "/docs/schema.md");
  const std::string table = schema_markdown();
  if (doc.find(table) == std::string::npos) {
    const std::string fresh = std::string(HOPBENCH_BINARY_DIR) + "/schema-table.md";
    std::ofstream(fresh, std::ios::binary) << table;
    FAIL("docs/schema.md does not hold the current table: paste " << fresh << " into it");
  }
}
