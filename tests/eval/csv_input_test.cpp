// csv_input_test.cpp: the CSV readers refuse impossible values (docs/hardening.md, bad input): negative
// counts, times and distances, values beyond what a batch can write, rows whose outcome, fall cause
// and fall time disagree, files that are not regular files; each error names file, line, column.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "eval/csv.h"
#include "tests/eval/synthetic.h"

using namespace hop;

namespace {

// `line` with cell `col` (0-based) replaced by `value`
std::string with_cell(const std::string& line, std::size_t col, const std::string& value) {
  std::vector<std::string> f;
  std::string body = line.substr(0, line.size() - 1), cell;
  std::size_t p = 0, c;
  while ((c = body.find(',', p)) != std::string::npos) f.push_back(body.substr(p, c - p)), p = c + 1;
  f.push_back(body.substr(p));
  REQUIRE(col < f.size());
  f[col] = value;
  std::string out;
  for (std::size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + f[i];
  return out + "\n";
}

// the 0-based index of column `name` in `header`
std::size_t column(const std::string& header, const std::string& name) {
  std::size_t idx = 0, p = 0;
  std::string h = header.substr(0, header.size() - 1) + ",";
  while (p < h.size()) {
    std::size_t c = h.find(',', p);
    if (h.substr(p, c - p) == name) return idx;
    ++idx;
    p = c + 1;
  }
  FAIL("no column " << name);
  return 0;
}

struct Edit {
  std::string cells;  ///< "col=value;col=value"
  std::string message;
};

std::string edited(const std::string& header, std::string line, const std::string& cells) {
  std::size_t p = 0;
  while (p < cells.size()) {
    std::size_t semi = cells.find(';', p);
    std::string kv = cells.substr(p, semi == std::string::npos ? std::string::npos : semi - p);
    std::size_t eq = kv.find('=');
    line = with_cell(line, column(header, kv.substr(0, eq)), kv.substr(eq + 1));
    if (semi == std::string::npos) break;
    p = semi + 1;
  }
  return line;
}

}  // namespace

TEST_CASE("csv input: runs.csv refuses impossible values, naming file, line and column", "[eval][csv][input]") {
  const std::string completed = format_csv(synth::run_row(3, "hills", "A", "base", "completed"));
  const std::string fell = format_csv(synth::run_row(3, "hills", "A", "base", "fell"));
  // both rows as written read back
  CHECK(format_csv(parse_run_row(completed, "runs.csv:2")) == completed);
  CHECK(format_csv(parse_run_row(fell, "runs.csv:2")) == fell);
  const std::string h = runs_csv_header();
  const std::vector<std::pair<std::string, Edit>> cases = {
      {completed, {"hops=-22", "runs.csv:5: column hops: -22 is out of range [0, 2147483647]"}},
      {completed, {"terrain=-1", "column terrain: -1 is out of range"}},
      {completed, {"slip_events=-1", "column slip_events: -1 is out of range"}},
      {completed, {"torque_limited_stances=-3", "column torque_limited_stances"}},
      {completed, {"arm_touches=-1", "column arm_touches"}},
      {completed, {"skid_events=-1", "column skid_events"}},
      {completed, {"stop_stances=-1", "column stop_stances"}},
      {completed, {"sim_time_s=1e308", "column sim_time_s: 1e308 is out of range [0, 3601]"}},
      {completed, {"sim_time_s=-1.0000", "column sim_time_s: -1.0000 is out of range"}},
      {completed, {"distance_m=1e300", "column distance_m: 1e300 is out of range"}},
      {completed, {"slip_distance_m=-0.1", "column slip_distance_m: -0.1 is out of range"}},
      {completed, {"max_friction_use=-0.5", "column max_friction_use"}},
      {completed, {"stride_cv=-0.1", "column stride_cv"}},
      {completed, {"stride_period=10000001", "column stride_period: 10000001 is out of range [0, 10000000]"}},
      {completed, {"chaos_p=1.5", "column chaos_p: 1.5 is out of range [0, 1]"}},
      {completed, {"chaotic=2", "column chaotic: 2 is out of range [0, 1]"}},
      {completed, {"stride_sampen=-1", "column stride_sampen"}},
      {completed, {"peak_force_bw=-1", "column peak_force_bw"}},
      {completed, {"difficulty=1.5", "column difficulty: 1.5 is out of range [0, 1]"}},
      {completed, {"stride_lyapunov=1e20", "column stride_lyapunov: 1e20 is out of range (magnitude at most 1e+15)"}},
      // outcome, cause and fall time must agree
      {completed, {"fall_cause=tilt", "column fall_cause: 'tilt' does not go with outcome 'completed'"}},
      {completed, {"fall_time_s=3.0000", "column fall_time_s: 3.0000 for a completed run (expected empty)"}},
      {completed, {"fall_x_m=3.0000", "column fall_x_m: 3.0000 for a completed run"}},
      {fell, {"fall_cause=", "column fall_cause: '' does not go with outcome 'fell'"}},
      {fell, {"fall_cause=stall", "'stall' does not go with outcome 'fell'"}},
      {fell, {"fall_cause=sim_error", "'sim_error' does not go with outcome 'fell'"}},
      {fell, {"outcome=stalled", "'tilt' does not go with outcome 'stalled'"}},
      {fell, {"outcome=sim_error", "'tilt' does not go with outcome 'sim_error'"}},
      {fell, {"fall_time_s=", "column fall_time_s: empty for outcome 'fell'"}},
      {fell, {"fall_time_s=99.0000", "column fall_time_s: 99.0000 is after the end of the run (sim_time_s 12.5000)"}},
      {completed, {"slip_events=0;slip_distance_m=0.50000", "column slip_distance_m: slip distance without slip_events"}},
  };
  for (const auto& [row, e] : cases) {
    INFO(e.cells);
    CHECK_THROWS_WITH(parse_run_row(edited(h, row, e.cells), "runs.csv:5"), Catch::Contains(e.message));
    CHECK_THROWS_WITH(parse_run_row(edited(h, row, e.cells), "runs.csv:5"), Catch::StartsWith("runs.csv:5: column "));
  }
  // the rows that are possible: a stall, a sim error at t = 0 (a run that failed outside its physics)
  for (const char* o : {"stalled", "sim_error"}) {
    const std::string l = format_csv(synth::run_row(1, "flat", "B", "k1", o));
    CHECK(format_csv(parse_run_row(l, "x")) == l);
  }
  RunRow e = synth::run_row(1, "flat", "B", "k1", "sim_error");
  e.fall_time_s = e.fall_x_m = e.sim_time_s = 0;
  CHECK_NOTHROW(parse_run_row(format_csv(e), "x"));
}

TEST_CASE("csv input: strides.csv and events.csv refuse impossible values", "[eval][csv][input]") {
  StrideRow s;
  s.terrain = 2, s.foot = "C", s.variant = "base", s.stride = 4;
  s.t_touchdown_s = 3.5, s.x_touchdown_m = 5.25, s.slope_deg = 4, s.ground_angle_error_deg = -1;
  s.length_m = 0.6, s.period_s = 0.7, s.apex_m = 1.2, s.friction_use = 0.4;
  const std::string sl = format_csv(s), sh = strides_csv_header();
  CHECK(format_csv(parse_stride_row(sl, "x")) == sl);
  for (const auto& [cells, msg] : std::vector<std::pair<std::string, std::string>>{
           {"stride=-1", "column stride: -1 is out of range"},
           {"t_touchdown_s=-0.5", "column t_touchdown_s"},
           {"t_touchdown_s=5000", "column t_touchdown_s: 5000 is out of range [0, 3601]"},
           {"slope_deg=95", "column slope_deg: 95 is out of range [-90, 90]"},
           {"period_s=-0.7", "column period_s"},
           {"slipped=2", "column slipped: 2 is out of range [0, 1]"},
           {"torque_limited=-1", "column torque_limited"},
           {"friction_use=-1", "column friction_use"},
           {"length_m=1e200", "column length_m"},
       }) {
    INFO(cells);
    CHECK_THROWS_WITH(parse_stride_row(edited(sh, sl, cells), "strides.csv:9"), Catch::Contains("strides.csv:9: " + msg));
  }
  EventRow ev;
  ev.terrain = 1, ev.foot = "A", ev.variant = "base", ev.t_s = 2, ev.x_m = 4, ev.segment = 3, ev.type = "slip";
  ev.value = 0.01, ev.unit = "m";
  const std::string el = format_csv(ev), eh = events_csv_header();
  CHECK(format_csv(parse_event_row(el, "x")) == el);
  for (const auto& [cells, msg] : std::vector<std::pair<std::string, std::string>>{
           {"t_s=-2", "column t_s"},
           {"segment=-2", "column segment: -2 is out of range"},
           {"value=-0.01", "column value: -0.01 is out of range"},
           {"terrain=-4", "column terrain"},
           {"unit=", "column unit: empty"},
           {"unit=km", "column unit: unknown value 'km'"},
           {"unit=cause_code", "column unit: 'cause_code' does not go with type 'slip'"},
       }) {
    INFO(cells);
    CHECK_THROWS_WITH(parse_event_row(edited(eh, el, cells), "events.csv:3"), Catch::Contains("events.csv:3: " + msg));
  }
}

TEST_CASE("csv input: summary and comparison rows refuse impossible values", "[eval][csv][input]") {
  SummaryRow r;
  r.foot = "A", r.variant = "base", r.terrain_class = "all", r.runs = 10, r.falls = 2, r.fall_rate = 0.2;
  r.fall_ci_low = 0.05, r.fall_ci_high = 0.5, r.hops = 100;
  const std::string l = format_csv(r), h = summary_csv_header();
  CHECK(format_csv(parse_summary_row(l, "x")) == l);
  CHECK_THROWS_WITH(parse_summary_row(edited(h, l, "falls=-2"), "summary.csv:2"), Catch::Contains("column falls"));
  CHECK_THROWS_WITH(parse_summary_row(edited(h, l, "fall_rate=1.5"), "summary.csv:2"), Catch::Contains("column fall_rate"));
  ComparisonRow c;
  c.a = "A/base", c.b = "B/base", c.terrain_class = "all", c.pairs = 4, c.neither = 4, c.p_exact = 1, c.p_holm = 1;
  c.verdict = "no_difference";
  c.a_foot = "A", c.a_variant = "base", c.b_foot = "B", c.b_variant = "base";
  const std::string cl = format_csv(c), ch = comparisons_csv_header();
  CHECK(format_csv(parse_comparison_row(cl, "x")) == cl);
  // the label and its parts must agree
  CHECK_THROWS_WITH(parse_comparison_row(edited(ch, cl, "b_foot=C"), "comparisons.csv:2"),
                    Catch::Contains("comparisons.csv:2: column b_foot: 'C' and b_variant 'base' do not make b 'B/base'"));
  CHECK_THROWS_WITH(parse_comparison_row(edited(ch, cl, "p_holm=1.2"), "comparisons.csv:2"),
                    Catch::Contains("column p_holm: 1.2 is out of range [0, 1]"));
  CHECK_THROWS_WITH(parse_comparison_row(edited(ch, cl, "pairs=-4"), "comparisons.csv:2"), Catch::Contains("column pairs"));
}

TEST_CASE("csv input: a directory or a device is not a runs.csv", "[eval][csv][input]") {
  char tmpl[] = "/tmp/hopbench-csv-input-XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  const std::string sub = dir + "/runs.csv";
  REQUIRE(mkdir(sub.c_str(), 0755) == 0);
  CHECK_THROWS_WITH(read_runs_csv(sub), Catch::Contains("runs.csv: not a regular file (a directory)"));
  CHECK_THROWS_WITH(read_strides_csv("/dev/zero"), Catch::Contains("/dev/zero: not a regular file"));
  CHECK_THROWS_WITH(read_events_csv("/dev/null"), Catch::Contains("/dev/null: not a regular file"));
  rmdir(sub.c_str());
  rmdir(dir.c_str());
}
