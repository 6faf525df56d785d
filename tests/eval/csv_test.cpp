// csv_test.cpp: CSV headers, fixed precision, empty cells, round trips and strict parsing.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "eval/csv.h"
#include "eval/summary.h"
#include "tests/eval/synthetic.h"

using namespace hop;

TEST_CASE("csv: headers are the spec's columns in order", "[eval][csv]") {
  CHECK(runs_csv_header() ==
        "terrain,terrain_class,foot,variant,outcome,fall_cause,fall_time_s,fall_x_m,sim_time_s,distance_m,hops,"
        "slip_events,slip_distance_m,torque_limited_stances,arm_touches,max_friction_use,stride_mean_m,stride_cv,"
        "stride_return_slope,stride_period,stride_lyapunov,stride_sampen,chaotic,"
        "skid_events,stop_stances,peak_force_bw,difficulty,chaos_note,backward_hops,chaos_p,"
        "cone_excess_share,cone_infeasible_share,loaded_s\n");
  CHECK(strides_csv_header().rfind(
            "terrain,foot,variant,stride,t_touchdown_s,x_touchdown_m,slope_deg,ground_angle_error_deg,length_m,"
            "period_s,apex_m,slipped,torque_limited", 0) == 0);
  CHECK(events_csv_header() == "terrain,foot,variant,t_s,x_m,segment,type,value,detail,unit\n");
  CHECK(summary_csv_header().rfind(
            "foot,variant,terrain_class,runs,falls,fall_rate,fall_ci_low,fall_ci_high,slips_per_100_hops,"
            "torque_limited_share,arm_touches_per_100_hops,mean_distance_m,median_stride_cv,chaotic_share", 0) == 0);
  // the model-health columns come after the pinned key columns and the earlier extra ones
  const std::string sh = summary_csv_header(),
                    tail = ",sim_errors,hops,skids_per_100_hops,stop_stance_share,peak_force_bw,backward_hops,"
                           "backward_hops_per_100_hops,cone_excess_share,cone_infeasible_share\n";
  CHECK(sh.substr(sh.size() - tail.size()) == tail);
  CHECK(comparisons_csv_header() ==
        "a,b,terrain_class,pairs,a_only_falls,b_only_falls,both_fall,neither,p_exact,p_holm,verdict,"
        "a_foot,a_variant,b_foot,b_variant\n");
}

TEST_CASE("csv: a run row with fixed precision and empty cells", "[eval][csv]") {
  RunRow r = synth::run_row(7, "hills", "C", "base", "completed");
  r.distance_m = 31.123456;
  r.stride_return_slope = -0.00001;  // rounds to zero: no sign
  CHECK(format_csv(r) ==
        "7,hills,C,base,completed,,,,40.0000,31.1235,40,2,0.01250,4,1,0.6100,0.5000,0.03000,0.0000,0,,,,30,1,3.625,0.5000,,,,,,\n");
  r.peak_force_bw = NAN;  // a record without the hopper's weight
  CHECK(format_csv(r).substr(format_csv(r).size() - 20) == ",30,1,,0.5000,,,,,,\n");
  r.difficulty = NAN;  // a terrain from a file
  r.chaos_note = "too_few_strides";
  CHECK(format_csv(r).substr(format_csv(r).size() - 29) == ",30,1,,,too_few_strides,,,,,\n");
  r.backward_hops = 3;  // strides that land behind the last touchdown
  CHECK(format_csv(r).substr(format_csv(r).size() - 30) == ",30,1,,,too_few_strides,3,,,,\n");
  r.chaos_p = 0.025;  // the chaos test's p-value: 1 / 40, exact at 4 decimals
  CHECK(format_csv(r).substr(format_csv(r).size() - 36) == ",30,1,,,too_few_strides,3,0.0250,,,\n");
  CHECK(parse_run_row(format_csv(r), "x").chaos_p == 0.025);
  CHECK(parse_run_row(format_csv(r), "x").backward_hops == 3);
  r.backward_hops = 41;  // more than the 40 hops: refused when read back
  CHECK_THROWS_WITH(parse_run_row(format_csv(r), "runs.csv:2"),
                    Catch::Contains("runs.csv:2: column backward_hops: more backward hops than hops"));
}

TEST_CASE("csv: round trips are identical", "[eval][csv]") {
  RunRow r = synth::run_row(12, "slippery", "A", "k008", "fell");
  r.stride_lyapunov = 0.6931;
  r.stride_sampen = 1.25;
  r.chaotic = 1;
  r.stride_period = 4;
  r.skid_events = 17;
  r.stop_stances = 3;
  r.peak_force_bw = 4.56789;
  std::string line = format_csv(r);
  CHECK(line.substr(line.size() - 25) == ",17,3,4.568,0.5000,,,,,,\n");
  RunRow back = parse_run_row(line, "runs.csv:2");
  CHECK(back.skid_events == 17);
  CHECK(back.stop_stances == 3);
  CHECK(back.peak_force_bw == 4.568);
  CHECK(format_csv(back) == line);

  StrideRow s;
  s.terrain = 1, s.foot = "B", s.variant = "base", s.stride = 3;
  s.t_touchdown_s = 3.141, s.x_touchdown_m = 2.5, s.slope_deg = -4.25, s.ground_angle_error_deg = NAN;
  s.length_m = 0.51234, s.period_s = 0.8, s.apex_m = 1.2, s.slipped = 1, s.torque_limited = 0, s.friction_use = 0.4;
  std::string sl = format_csv(s);
  CHECK(sl == "1,B,base,3,3.1410,2.5000,-4.250,,0.5123,0.8000,1.2000,1,0,0.4000\n");
  CHECK(format_csv(parse_stride_row(sl, "x")) == sl);

  EventRow e{4, "C", "base", 1.25, 3.5, 17, "slip", 0.0042, "ground", "m"};
  std::string el = format_csv(e);
  CHECK(el == "4,C,base,1.2500,3.5000,17,slip,0.00420,ground,m\n");
  CHECK(format_csv(parse_event_row(el, "x")) == el);
  EventRow skid{4, "C", "base", 0.75, 3.25, 17, "skid", 0.0125, "obstacle", "m"};
  CHECK(format_csv(parse_event_row(format_csv(skid), "x")) == "4,C,base,0.7500,3.2500,17,skid,0.01250,obstacle,m\n");
  EventRow err{4, "C", "base", 2.0, 3.5, 17, "sim_error", 5, csv_safe_text("ODE: \"bad\", NaN\nhere"), "cause_code"};
  std::string errl = format_csv(err);
  CHECK(errl == "4,C,base,2.0000,3.5000,17,sim_error,5.00000,ODE: 'bad'; NaN here,cause_code\n");
  CHECK(format_csv(parse_event_row(errl, "x")) == errl);
  // the unit goes with the type: a slip's value in seconds is refused
  CHECK_THROWS_WITH(parse_event_row("4,C,base,1.2500,3.5000,17,slip,0.00420,ground,s\n", "events.csv:2"),
                    Catch::Contains("events.csv:2: column unit: 's' does not go with type 'slip' (expected 'm')"));

  std::vector<RunRow> runs;
  for (int t = 0; t < 6; ++t) {
    runs.push_back(synth::run_row(t, "flat", "A", "base", t < 3 ? "fell" : "completed"));
    runs.push_back(synth::run_row(t, "flat", "B", "base", "completed"));
  }
  for (const SummaryRow& sr : summarize(runs)) {
    CHECK(format_csv(parse_summary_row(format_csv(sr), "x")) == format_csv(sr));
    SummaryRow back = parse_summary_row(format_csv(sr), "x");
    CHECK(back.skids_per_100_hops == Approx(75.0));  // 30 skids in 40 hops each
    CHECK(back.stop_stance_share == Approx(0.025));
    CHECK(back.peak_force_bw == Approx(sr.peak_force_bw).margin(5e-4));
  }
  for (const ComparisonRow& cr : compare_pairs(runs, 0.05))
    CHECK(format_csv(parse_comparison_row(format_csv(cr), "x")) == format_csv(cr));
}

TEST_CASE("csv: strict parsing names where and which column", "[eval][csv]") {
  std::string good = format_csv(synth::run_row(1, "flat", "A", "base", "completed"));
  good.pop_back();
  auto msg = [](const std::string& line) {
    try {
      parse_run_row(line, "out/runs.csv:5");
    } catch (const CsvError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(msg(good) == "no error");
  CHECK(msg(good + ",1") == "out/runs.csv:5: expected 33 columns, found 34");
  std::string bad_hops = good;
  bad_hops.replace(bad_hops.find(",40,2,"), 6, ",4x,2,");
  CHECK(msg(bad_hops) == "out/runs.csv:5: column hops: not an integer: '4x'");
  std::string bad_outcome = good;
  bad_outcome.replace(bad_outcome.find("completed"), 9, "crashed");
  CHECK(msg(bad_outcome) == "out/runs.csv:5: column outcome: unknown value 'crashed'");
  std::string nan_time = good;
  nan_time.replace(nan_time.find(",40.0000,"), 9, ",nan,");
  CHECK(msg(nan_time) == "out/runs.csv:5: column sim_time_s: not a number: 'nan'");
  std::string empty_required = good;
  empty_required.replace(empty_required.find(",40.0000,"), 9, ",,");
  CHECK(msg(empty_required) == "out/runs.csv:5: column sim_time_s: empty");
  std::string spaced = good;
  spaced.replace(spaced.find(",40.0000,"), 9, ", 40.0,");
  CHECK(msg(spaced).find("column sim_time_s") != std::string::npos);
  CHECK(msg(good + "\r").find("column loaded_s") != std::string::npos);
  std::string bad_skids = good;
  bad_skids.replace(bad_skids.rfind(",30,1,"), 6, ",-x,1,");
  CHECK(msg(bad_skids) == "out/runs.csv:5: column skid_events: not an integer: '-x'");
}

TEST_CASE("csv: names with commas are refused when writing", "[eval][csv]") {
  RunRow r = synth::run_row(1, "flat", "A", "a,b", "completed");
  CHECK_THROWS_AS(format_csv(r), CsvError);
}

TEST_CASE("csv: whole files check the header and line ends", "[eval][csv]") {
  const std::string path = std::string(HOPBENCH_BINARY_DIR) + "/eval_csv_test_runs.csv";
  std::vector<RunRow> rows = {synth::run_row(0, "flat", "A", "base", "completed"),
                              synth::run_row(1, "hills", "A", "base", "fell")};
  {
    std::ofstream f(path, std::ios::binary);
    f << runs_csv_header();
    for (const RunRow& r : rows) f << format_csv(r);
  }
  std::vector<RunRow> back = read_runs_csv(path);
  REQUIRE(back.size() == 2);
  CHECK(format_csv(back[1]) == format_csv(rows[1]));
  {
    std::ofstream f(path, std::ios::binary);
    f << "terrain,class\n";
  }
  CHECK_THROWS_WITH(read_runs_csv(path), Catch::Contains(":1: header differs"));
  {
    std::ofstream f(path, std::ios::binary);
    std::string last = format_csv(rows[1]);
    last.pop_back();
    f << runs_csv_header() << format_csv(rows[0]) << last;
  }
  CHECK_THROWS_WITH(read_runs_csv(path), Catch::Contains(":3: last line does not end with a newline"));
  {
    std::ofstream f(path, std::ios::binary);
    f << runs_csv_header() << format_csv(rows[0]) << "1,hills\n";
  }
  CHECK_THROWS_WITH(read_runs_csv(path), Catch::Contains("eval_csv_test_runs.csv:3: expected 33 columns"));
  {
    // runs.csv of version 1 (no skid_events, stop_stances, peak_force_bw): refused
    std::ofstream f(path, std::ios::binary);
    std::string old = runs_csv_header();
    old.erase(old.find(",skid_events"));
    std::string row = format_csv(rows[0]);
    for (int k = 0; k < 6; ++k) row.erase(row.rfind(','));
    f << old << "\n" << row << "\n";
  }
  CHECK_THROWS_WITH(read_runs_csv(path), Catch::Contains(":1: header differs"));
  std::remove(path.c_str());
  CHECK_THROWS_WITH(read_runs_csv(path), Catch::Contains("cannot open"));
}

TEST_CASE("csv: csv_rounded is the value as written", "[eval][csv]") {
  CHECK(csv_rounded(0.51236, 4) == 0.5124);
  CHECK(csv_rounded(-0.00004, 4) == 0.0);
  CHECK(std::isnan(csv_rounded(NAN, 4)));
}

TEST_CASE("csv: sort orders", "[eval][csv]") {
  RunRow a = synth::run_row(2, "flat", "A", "base", "completed"), b = synth::run_row(10, "flat", "A", "base", "completed");
  CHECK(run_order(a, b));  // numeric terrain order, not text
  EventRow e1{1, "A", "base", 2.0, 0, 0, "slip", 0, "", "m"}, e2{1, "A", "base", 10.0, 0, 0, "arm_touch", 0, "", "s"};
  CHECK(event_order(e1, e2));
}

TEST_CASE("csv: outcomes and fall causes are enums that round-trip through their names", "[eval]") {
  for (Outcome o : {Outcome::completed, Outcome::fell, Outcome::stalled, Outcome::sim_error}) {
    Outcome back = Outcome::completed;
    REQUIRE(parse_outcome(to_string(o), &back));
    CHECK(back == o);
  }
  for (FallCause c : {FallCause::none, FallCause::body_contact, FallCause::tilt, FallCause::collapse,
                      FallCause::stall, FallCause::sim_error}) {
    FallCause back = FallCause::sim_error;
    REQUIRE(parse_fall_cause(to_string(c), &back));
    CHECK(back == c);
  }
  Outcome o = Outcome::fell;
  CHECK_FALSE(parse_outcome("Fell", &o));
  CHECK(o == Outcome::fell);  // unchanged on failure
}
