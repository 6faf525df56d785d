// health_test.cpp: touchdown skids against stance slips, stances at the end of leg travel and the
// peak ground force in body weights, from synthetic run records.
#include <catch2/catch.hpp>

#include <cmath>

#include "eval/csv.h"
#include "eval/evaluate.h"
#include "eval/summary.h"
#include "tests/eval/synthetic.h"

using namespace hop;

namespace {

// the types of the slip-like events in time order, e.g. "skid slip"
std::string slip_types(const RunEvaluation& ev) {
  std::string s;
  for (const EventRow& e : ev.events)
    if (e.type == "slip" || e.type == "skid") s += (s.empty() ? "" : " ") + e.type;
  return s;
}

// the foot slides at `speed` for `ms` samples from time t
void slide(RunRecord& rec, double t, int ms, float speed) {
  std::size_t i0 = synth::at(rec, t);
  for (std::size_t i = i0; i < i0 + static_cast<std::size_t>(ms); ++i) rec.samples[i].slip_speed = speed;
}

// a gait whose record knows the hopper's weight (100 N): the leg force Fh ramps from 0 to 200 N
// over 30 ms after each touchdown, so the leg is loaded (Fh >= 100 N) about 15 ms in
synth::Gait loaded_gait() {
  synth::Gait g;
  g.weight_n = 100;
  g.load_s = 0.03;
  return g;
}

}  // namespace

TEST_CASE("health: a slip from touchdown is a skid, one in mid-stance a stance slip", "[eval][health]") {
  Terrain t = synth::flat_terrain();
  // touchdowns at 0.6, 1.4, 2.2 and 3.0 s; stances of 0.2 s
  RunRecord rec = synth::hopping_run({0.5, 0.5, 0.5}, t, loaded_gait());
  slide(rec, 0.6, 14, 0.5f);    // lands sliding, stops before the leg is loaded: a skid of 7 mm
  slide(rec, 1.5, 20, -0.3f);   // mid-stance: a stance slip of 6 mm
  slide(rec, 2.2, 15, 0.3f);    // both in one stance
  slide(rec, 2.3, 12, 0.3f);
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  CHECK(slip_types(ev) == "skid slip skid slip");
  CHECK(ev.run.skid_events == 2);
  CHECK(ev.run.slip_events == 2);
  // slip distance is the stance slips' only
  CHECK(ev.run.slip_distance_m == Approx(0.3 * 0.020 + 0.3 * 0.012).margin(1e-6));
  const EventRow& skid = ev.events.front();
  CHECK(skid.type == "skid");
  CHECK(skid.t_s == Approx(0.6).margin(1e-9));
  CHECK(skid.x_m == Approx(1.0).margin(1e-6));
  CHECK(skid.value == Approx(0.5 * 0.014).margin(1e-6));
  // strides.csv `slipped` is a stance slip: the first stance only skidded
  REQUIRE(ev.strides.size() == 3);
  CHECK(ev.strides[0].slipped == 0);
  CHECK(ev.strides[1].slipped == 1);
  CHECK(ev.strides[2].slipped == 1);
  // and the skid passes through events.csv
  CHECK(format_csv(skid) == "3,B,base,0.6000,1.0000,0,skid,0.00700,ground,m\n");
  CHECK(format_csv(parse_event_row(format_csv(skid), "events.csv:2")) == format_csv(skid));
}

TEST_CASE("health: the leg's load decides; without the weight the touchdown window does", "[eval][health]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5, 0.5}, t, loaded_gait());
  slide(rec, 1.405, 12, 0.2f);  // 5 ms after touchdown: Fh 33 N, not loaded
  slide(rec, 2.225, 20, 0.2f);  // 25 ms after touchdown: Fh 167 N, loaded
  slide(rec, 3.07, 20, 0.2f);   // 70 ms after touchdown: after the 60 ms window
  EvalParams p;
  CHECK(slip_types(evaluate_run(rec, t, p)) == "skid slip slip");

  // an old record without the weight: the 60 ms window alone
  RunRecord old = rec;
  old.weight_n = 0;
  CHECK(slip_types(evaluate_run(old, t, p)) == "skid skid slip");
  // a load the leg never reaches (3 weights): loaded when the window ends
  EvalParams heavy = p;
  heavy.skid_load_fraction = 3;
  CHECK(slip_types(evaluate_run(rec, t, heavy)) == "skid skid slip");
  // a shorter window than the load build-up: it ends the touchdown part first
  EvalParams short_window = p;
  short_window.skid_window_s = 0.004;
  CHECK(slip_types(evaluate_run(rec, t, short_window)) == "slip slip slip");
  // a window of 0 turns skids off: every episode is a stance slip, as before the split
  EvalParams no_skids = p;
  no_skids.skid_window_s = 0;
  RunEvaluation ev = evaluate_run(old, t, no_skids);
  CHECK(slip_types(ev) == "slip slip slip");
  CHECK(ev.run.skid_events == 0);
}

TEST_CASE("health: a skid that goes on after the leg is loaded is a stance slip from the loading",
          "[eval][health]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5}, t, loaded_gait());
  const std::size_t td = synth::at(rec, 1.4);
  std::size_t loaded = td;
  while (rec.samples[loaded].fh < 100) ++loaded;
  REQUIRE(loaded - td >= 10);
  REQUIRE(loaded - td <= 20);
  slide(rec, 1.4, 100, 0.4f);  // from touchdown through loading to mid-stance
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  // events.csv keeps both: the skid up to the loading, the slip from it
  CHECK(slip_types(ev) == "skid slip");
  CHECK(ev.run.skid_events == 1);
  CHECK(ev.run.slip_events == 1);
  const double skid_m = 0.4 * 0.001 * static_cast<double>(loaded - td);
  REQUIRE(ev.events.size() >= 2);
  CHECK(ev.events[0].t_s == Approx(1.4).margin(1e-9));
  CHECK(ev.events[0].value == Approx(skid_m).margin(1e-6));
  CHECK(ev.events[1].t_s == Approx(rec.samples[loaded].t).margin(1e-9));
  CHECK(ev.events[1].value == Approx(0.4 * 0.1 - skid_m).margin(1e-6));
  CHECK(ev.run.slip_distance_m == Approx(0.4 * 0.1 - skid_m).margin(1e-6));
  // the stance slipped: the stride says so
  REQUIRE(!ev.strides.empty());
  CHECK(ev.strides.back().slipped == 1);

  // a skid that ends less than eval.slip_min_s after the loading stays one skid, all of its distance
  RunRecord brief = synth::hopping_run({0.5, 0.5}, t, loaded_gait());
  const int ends_after = static_cast<int>(loaded - td) + 9;
  slide(brief, 1.4, ends_after, 0.4f);
  RunEvaluation one = evaluate_run(brief, t, EvalParams{});
  CHECK(slip_types(one) == "skid");
  CHECK(one.run.slip_events == 0);
  CHECK(one.events.front().value == Approx(0.4 * 0.001 * ends_after).margin(1e-6));
  // ten samples after the loading: a stance slip too
  slide(brief, 1.4, ends_after + 1, 0.4f);
  CHECK(slip_types(evaluate_run(brief, t, EvalParams{})) == "skid slip");
}

TEST_CASE("health: a stance that begins with the record has no touchdown skid", "[eval][health]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5}, t);
  std::size_t first = synth::at(rec, 0.6);
  rec.samples.erase(rec.samples.begin(), rec.samples.begin() + static_cast<long>(first));
  // sliding from the first sample (the record begins in the stance of 0.6 s) and from sample 800,
  // the touchdown of 1.4 s
  for (std::size_t i = 0; i < 20; ++i) rec.samples[i].slip_speed = 0.3f;
  for (std::size_t i = 800; i < 820; ++i) rec.samples[i].slip_speed = 0.3f;
  REQUIRE(rec.samples[800].t == Approx(1.4));
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  CHECK(slip_types(ev) == "slip skid");
}

TEST_CASE("health: stances that reach the end of leg travel", "[eval][health]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5, 0.5}, t);
  auto flag = [&](double from, double to) {
    for (std::size_t i = synth::at(rec, from); i < synth::at(rec, to); ++i) rec.samples[i].flags |= kLegEndOfTravel;
  };
  flag(0.7, 0.701);   // one sample of the first stance
  flag(2.25, 2.3);    // 50 ms of the third
  flag(1.0, 1.2);     // in flight (the leg extended against its stop): no stance
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  CHECK(ev.run.stop_stances == 2);
  CHECK(evaluate_run(synth::hopping_run({0.5, 0.5, 0.5}, t), t, EvalParams{}).run.stop_stances == 0);
}

TEST_CASE("health: peak ground force in body weights", "[eval][health]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5}, t, loaded_gait());
  rec.samples[synth::at(rec, 1.45)].fn = 512.0f;
  rec.samples[synth::at(rec, 1.46)].fn = NAN;  // a non-finite force is no peak
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  CHECK(ev.run.peak_force_bw == Approx(5.12).margin(1e-6));
  CHECK(format_csv(ev.run).find(",5.120,") != std::string::npos);
  // no weight in the record: an empty cell
  rec.weight_n = 0;
  RunEvaluation old = evaluate_run(rec, t, EvalParams{});
  CHECK(std::isnan(old.run.peak_force_bw));
  std::string line = format_csv(old.run);
  CHECK(std::isnan(parse_run_row(line, "runs.csv:2").peak_force_bw));
  // no samples at all
  RunRecord empty;
  empty.weight_n = 100;
  CHECK(std::isnan(evaluate_run(empty, t, EvalParams{}).run.peak_force_bw));
}

TEST_CASE("health: summary rates of skids, stop stances and the median peak force", "[eval][health]") {
  std::vector<RunRow> runs;
  // foot A: 5 runs of 40 hops each (run_row), peaks 1, 2, 3, 4 bw and one without a weight
  for (int k = 0; k < 5; ++k) {
    RunRow r = synth::run_row(k, k < 3 ? "hills" : "flat", "A", "base", "completed");
    r.skid_events = 10 * k;
    r.stop_stances = k;
    r.peak_force_bw = k < 4 ? 1.0 + k : NAN;
    runs.push_back(r);
  }
  // a sim_error run counts in no rate and in no median
  RunRow bad = synth::run_row(5, "flat", "A", "base", "sim_error");
  bad.skid_events = 1000;
  bad.stop_stances = 1000;
  bad.peak_force_bw = 1e6;
  runs.push_back(bad);
  std::vector<SummaryRow> s = summarize(runs);
  const SummaryRow& all = s.back();
  REQUIRE(all.terrain_class == "all");
  CHECK(all.hops == 200);
  CHECK(all.skids_per_100_hops == Approx(100.0 * 100 / 200));
  CHECK(all.stop_stance_share == Approx(10.0 / 200));
  CHECK(all.peak_force_bw == Approx(2.5));  // median of 1, 2, 3, 4
  const SummaryRow& flat = s[0];
  REQUIRE(flat.terrain_class == "flat");
  CHECK(flat.peak_force_bw == Approx(4.0));  // 4 and one empty
  const SummaryRow& hills = s[1];
  CHECK(hills.peak_force_bw == Approx(2.0));
  CHECK(hills.stop_stance_share == Approx(3.0 / 120));
  // a group without any peak or hops: empty cells
  std::vector<RunRow> none = {synth::run_row(0, "flat", "C", "base", "sim_error")};
  SummaryRow e = summarize(none).back();
  CHECK(std::isnan(e.skids_per_100_hops));
  CHECK(std::isnan(e.stop_stance_share));
  CHECK(std::isnan(e.peak_force_bw));
  std::string line = format_csv(e);
  CHECK(line.substr(line.size() - 8) == ",,,0,,,\n");  // then backward_hops 0 of 0 hops, no rate, no cone
}
