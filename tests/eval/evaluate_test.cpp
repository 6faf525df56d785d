// evaluate_test.cpp: events and strides from synthetic run records.
#include <catch2/catch.hpp>

#include <cmath>

#include "eval/csv.h"
#include "eval/evaluate.h"
#include "tests/eval/synthetic.h"
#include "util/units.h"

using namespace hop;

namespace {

int count_type(const RunEvaluation& ev, const std::string& type) {
  int n = 0;
  for (const EventRow& e : ev.events) n += e.type == type;
  return n;
}

const EventRow* first_of(const RunEvaluation& ev, const std::string& type) {
  for (const EventRow& e : ev.events)
    if (e.type == type) return &e;
  return nullptr;
}

}  // namespace

TEST_CASE("evaluate: a known stride sequence gives its lengths, periods and apexes", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  std::vector<double> lengths = {0.50, 0.62, 0.55, 0.48, 0.70};
  synth::Gait g;
  RunRecord rec = synth::hopping_run(lengths, t, g);
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});

  REQUIRE(ev.strides.size() == lengths.size());
  CHECK(ev.run.hops == static_cast<int>(lengths.size()) + 1);
  double x = g.x0;
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    const StrideRow& s = ev.strides[k];
    CHECK(s.stride == static_cast<int>(k));
    CHECK(s.length_m == Approx(lengths[k]).margin(1e-6));
    CHECK(s.period_s == Approx(g.stance_s + g.flight_s).margin(1e-9));
    CHECK(s.t_touchdown_s == Approx(g.flight_s + k * (g.stance_s + g.flight_s)).margin(1e-9));
    CHECK(s.x_touchdown_m == Approx(x).margin(1e-6));
    CHECK(s.apex_m == Approx(g.leg + g.hop).margin(1e-6));
    CHECK(s.slope_deg == Approx(0.0).margin(1e-12));
    CHECK(s.slipped == 0);
    CHECK(s.torque_limited == 0);
    x += lengths[k];
  }
  CHECK(ev.run.stride_mean_m == Approx(0.57).margin(1e-6));
  CHECK(ev.run.distance_m == Approx(0.5 + 0.5 + 0.62 + 0.55 + 0.48 + 0.70).margin(1e-5));
  CHECK(std::isnan(ev.run.stride_cv));  // 5 strides < eval.stride_min_n
  CHECK(ev.run.slip_events == 0);
  CHECK(ev.events.empty());
  CHECK(ev.run.outcome == Outcome::completed);
  CHECK(std::isnan(ev.run.fall_time_s));
  CHECK(ev.run.max_friction_use == Approx(0.0));
}

TEST_CASE("evaluate: a periodic gait of 30 strides is found periodic", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  std::vector<double> lengths;
  for (int i = 0; i < 30; ++i) lengths.push_back(i % 2 ? 0.45 : 0.60);
  RunEvaluation ev = evaluate_run(synth::hopping_run(lengths, t), t, EvalParams{});
  REQUIRE(ev.strides.size() == 30);
  CHECK(ev.run.stride_period == 2);
  CHECK(ev.run.chaotic == 0);
  CHECK(ev.run.stride_return_slope == Approx(-1.0).margin(0.05));
  CHECK(std::isnan(ev.run.stride_lyapunov));  // 30 < eval.lyapunov_min_n
}

TEST_CASE("evaluate: a 0.2 s slip at a known speed is one event with its distance", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  synth::Gait g;
  g.stance_s = 0.3;  // stances start at 0.6 + 0.9 k s
  RunRecord rec = synth::hopping_run({0.5, 0.5, 0.5}, t, g);
  // slip in the second stance (from 1.5 s) from 1.57 s for 0.2 s at -0.3 m/s: after the 60 ms
  // touchdown window, so a stance slip, not a skid
  std::size_t i0 = synth::at(rec, 1.57);
  for (std::size_t i = i0; i < i0 + 200; ++i) rec.samples[i].slip_speed = -0.3f;
  // a too-short slip (5 ms) in the third stance, a slip in flight: neither counts
  std::size_t j0 = synth::at(rec, 2.45);
  for (std::size_t i = j0; i < j0 + 5; ++i) rec.samples[i].slip_speed = 0.4f;
  std::size_t f0 = synth::at(rec, 1.9);
  for (std::size_t i = f0; i < f0 + 50; ++i) rec.samples[i].slip_speed = 1.0f;

  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  REQUIRE(count_type(ev, "slip") == 1);
  const EventRow* e = first_of(ev, "slip");
  CHECK(e->t_s == Approx(1.57).margin(1e-9));
  CHECK(e->value == Approx(0.2 * 0.3).margin(1e-6));
  CHECK(e->x_m == Approx(1.5).margin(1e-6));
  CHECK(e->segment == 0);
  CHECK(e->unit == "m");
  CHECK(e->detail == "ground");  // the foot's contact was not on an obstacle
  CHECK(ev.run.slip_events == 1);
  CHECK(ev.run.slip_distance_m == Approx(0.06).margin(1e-6));
  CHECK(ev.strides[1].slipped == 1);
  CHECK(ev.strides[0].slipped == 0);
  CHECK(ev.strides[2].slipped == 0);
}

TEST_CASE("evaluate: slip_min_s is the shortest slip that counts", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5}, t);
  // stances from 0.6 and 1.4 s; every slip starts after the 60 ms touchdown window
  std::size_t i0 = synth::at(rec, 0.7);
  for (std::size_t i = i0; i < i0 + 10; ++i) rec.samples[i].slip_speed = 0.1f;  // exactly 10 ms
  // two slips in one stance separated by a sticking sample are two events
  std::size_t j0 = synth::at(rec, 1.5);
  for (std::size_t i = j0; i < j0 + 30; ++i) rec.samples[i].slip_speed = i == j0 + 15 ? 0.0f : 0.2f;
  EvalParams p;
  RunEvaluation ev = evaluate_run(rec, t, p);
  CHECK(count_type(ev, "slip") == 3);
  p.slip_min_s = 0.011;
  CHECK(count_type(evaluate_run(rec, t, p), "slip") == 2);
  p.slip_speed = 0.15;
  CHECK(count_type(evaluate_run(rec, t, p), "slip") == 2);
  p.slip_speed = 0.25;
  CHECK(count_type(evaluate_run(rec, t, p), "slip") == 0);
}

TEST_CASE("evaluate: contact chatter is debounced", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5, 0.5}, t);
  // a 2 ms dropout in the middle of the second stance
  std::size_t i0 = synth::at(rec, 1.5);
  rec.samples[i0].flags &= static_cast<std::uint8_t>(~kFootContact);
  rec.samples[i0 + 1].flags &= static_cast<std::uint8_t>(~kFootContact);
  EvalParams p;
  RunEvaluation ev = evaluate_run(rec, t, p);
  CHECK(ev.run.hops == 4);
  CHECK(ev.strides.size() == 3);
  // without debouncing the dropout is a liftoff and a touchdown
  p.contact_debounce_s = 0;
  p.min_flight_s = 0;
  RunEvaluation raw = evaluate_run(rec, t, p);
  CHECK(raw.run.hops == 5);
  // touchdown is dated at the first contact sample, not when the debounce completes
  CHECK(ev.strides[0].t_touchdown_s == Approx(0.6).margin(1e-9));
}

TEST_CASE("evaluate: find_stances on a hand-made flag pattern", "[eval][evaluate]") {
  // on 3..7, a 1-sample dropout at 8, on 9, off 10..12, on 13..19; debounce 3 samples
  std::vector<ServoSample> s(20);
  for (int i : {3, 4, 5, 6, 7, 9, 13, 14, 15, 16, 17, 18, 19}) s[static_cast<std::size_t>(i)].flags = kFootContact;
  auto st = find_stances(s, 3);
  REQUIRE(st.size() == 2);
  CHECK(st[0].touchdown == 3);
  CHECK(st[0].liftoff == 10);  // the dropout at 8 is too short; 10..12 is a liftoff dated 10
  CHECK(st[1].touchdown == 13);
  CHECK(st[1].liftoff == 20);  // ends in stance
  // a contact shorter than the debounce is no stance at all
  std::vector<ServoSample> blip(10);
  blip[4].flags = blip[5].flags = kFootContact;
  CHECK(find_stances(blip, 3).empty());
  CHECK(find_stances(blip, 1).size() == 1);
}

TEST_CASE("evaluate: find_stances counts a flight step's sample for the periods it stands for", "[eval][evaluate]") {
  // on 0..4, off 5..7 (three samples, but the middle one a 5-period flight step: 7 periods), on 8..12
  std::vector<ServoSample> s(13);
  for (int i : {0, 1, 2, 3, 4, 8, 9, 10, 11, 12}) s[static_cast<std::size_t>(i)].flags = kFootContact;
  s[6].steps = 5;
  // a liftoff needs 6 periods off: 1 + 5 + 1 = 7 of them, though only 3 samples
  auto st = find_stances(s, 2, 6);
  REQUIRE(st.size() == 2);
  CHECK(st[0].liftoff == 5);
  CHECK(st[1].touchdown == 8);
  // counted in samples (each one period) the same break would be a bounce inside one stance
  s[6].steps = 1;
  CHECK(find_stances(s, 2, 6).size() == 1);
}

TEST_CASE("evaluate: torque-limited stances and arm touches", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5, 0.5}, t);
  // Tb clipped for 60 ms in the first stance, 30 + 30 ms in the second, 5 ms in the third: the first
  // two are torque-limited (50 ms in all, eval.torque_limited_min_s), the third is not
  for (std::size_t i = synth::at(rec, 0.62); i < synth::at(rec, 0.68); ++i) rec.samples[i].flags |= kTbClipped;
  for (std::size_t i = synth::at(rec, 1.41); i < synth::at(rec, 1.44); ++i) rec.samples[i].flags |= kTbClipped;
  for (std::size_t i = synth::at(rec, 1.50); i < synth::at(rec, 1.53); ++i) rec.samples[i].flags |= kTbClipped;
  for (std::size_t i = synth::at(rec, 2.3); i < synth::at(rec, 2.305); ++i) rec.samples[i].flags |= kTbClipped;
  // two arm touches
  for (std::size_t i = synth::at(rec, 1.0); i < synth::at(rec, 1.02); ++i) rec.samples[i].flags |= kArmTouch;
  for (std::size_t i = synth::at(rec, 2.0); i < synth::at(rec, 2.1); ++i) rec.samples[i].flags |= kArmTouch;
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  CHECK(ev.run.torque_limited_stances == 2);
  CHECK(count_type(ev, "torque_limit") == 2);
  const EventRow* tl = first_of(ev, "torque_limit");
  CHECK(tl->t_s == Approx(0.62).margin(1e-9));
  CHECK(tl->value == Approx(0.06).margin(1e-9));
  CHECK(tl->unit == "s");
  CHECK(ev.strides[0].torque_limited == 1);
  CHECK(ev.strides[1].torque_limited == 1);
  CHECK(ev.strides[2].torque_limited == 0);
  CHECK(ev.run.arm_touches == 2);
  CHECK(count_type(ev, "arm_touch") == 2);
  const EventRow* at = first_of(ev, "arm_touch");
  CHECK(at->value == Approx(0.02).margin(1e-9));
  CHECK(at->unit == "s");
  // with no least clipped time every clip makes a torque-limited stance
  EvalParams any_clip;
  any_clip.torque_limited_min_s = 0;
  RunEvaluation ev0 = evaluate_run(rec, t, any_clip);
  CHECK(ev0.run.torque_limited_stances == 3);
  CHECK(ev0.strides[2].torque_limited == 1);
  CHECK(at->detail.empty());
  // events in time order
  for (std::size_t k = 1; k < ev.events.size(); ++k) CHECK(ev.events[k - 1].t_s <= ev.events[k].t_s);
}

TEST_CASE("evaluate: friction use ignores unloaded samples", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5}, t);
  rec.samples[synth::at(rec, 0.7)].ft = 80.0f;    // 0.4 at 200 N
  rec.samples[synth::at(rec, 1.5)].ft = -120.0f;  // 0.6
  ServoSample& light = rec.samples[synth::at(rec, 1.55)];
  light.fn = 2.0f;                                // below the 5 N floor
  light.ft = 1.9f;
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  CHECK(ev.strides[0].friction_use == Approx(0.4).margin(1e-6));
  CHECK(ev.strides[1].friction_use == Approx(0.6).margin(1e-6));
  CHECK(ev.run.max_friction_use == Approx(0.6).margin(1e-6));
}

TEST_CASE("evaluate: true slope and the foot's ground-angle error", "[eval][evaluate]") {
  const double slope = 10 * kPi / 180;
  Terrain t = synth::sloped_terrain(slope);
  RunRecord rec = synth::hopping_run({0.5, 0.5, 0.5}, t);
  // estimate 12 deg over the first 50 ms of each stance, garbage later (not averaged)
  for (ServoSample& s : rec.samples) s.ground_angle_est = static_cast<float>(50 * kPi / 180);
  for (double td : {0.6, 1.4, 2.2})
    for (std::size_t i = synth::at(rec, td); i < synth::at(rec, td + 0.05); ++i)
      rec.samples[i].ground_angle_est = static_cast<float>(12 * kPi / 180);
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  REQUIRE(ev.strides.size() == 3);
  for (const StrideRow& s : ev.strides) {
    CHECK(s.slope_deg == Approx(10.0).margin(1e-9));
    CHECK(s.ground_angle_error_deg == Approx(2.0).margin(1e-4));
    CHECK(s.apex_m == Approx(1.2).margin(1e-5));  // measured above the sloped ground
  }
}

TEST_CASE("evaluate: a fall gives a fall event with its cause code", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5}, t);
  rec.end.outcome = Outcome::fell;
  rec.end.cause = FallCause::tilt;
  rec.end.fall_time_s = 2.1;
  rec.end.fall_x_m = 2.0;
  rec.end.sim_time_s = 2.1;
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  CHECK(ev.run.outcome == Outcome::fell);
  CHECK(ev.run.fall_cause == FallCause::tilt);
  CHECK(ev.run.fall_time_s == 2.1);
  REQUIRE(count_type(ev, "fall") == 1);
  const EventRow* f = first_of(ev, "fall");
  CHECK(f->value == 2);  // tilt
  CHECK(f->unit == "cause_code");
  CHECK(f->detail == "tilt");
  CHECK(f->t_s == 2.1);
  CHECK(f->segment == 0);
  CHECK(ev.events.back().type == "fall");
}

TEST_CASE("evaluate: a sim_error without a finite place still gives an event", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5}, t);
  rec.samples.back().hip_x = NAN;
  rec.end.outcome = Outcome::sim_error;
  rec.end.cause = FallCause::sim_error;
  rec.end.fall_time_s = NAN;
  rec.end.fall_x_m = NAN;
  rec.end.sim_time_s = 2.0;
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  REQUIRE(count_type(ev, "sim_error") == 1);
  CHECK(first_of(ev, "sim_error")->t_s == 2.0);
  CHECK(first_of(ev, "sim_error")->value == 5);
  CHECK(std::isnan(ev.run.distance_m));
  // and every row formats (no throw on a non-finite required value)
  CHECK_NOTHROW(format_csv(ev.run));
  for (const EventRow& e : ev.events) CHECK_NOTHROW(format_csv(e));
}

TEST_CASE("evaluate: an empty record or one that starts in stance", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  RunRecord empty;
  RunEvaluation ev = evaluate_run(empty, t, EvalParams{});
  CHECK(ev.run.hops == 0);
  CHECK(ev.strides.empty());
  CHECK(std::isnan(ev.run.distance_m));
  CHECK(std::isnan(ev.run.stride_mean_m));
  CHECK(std::isnan(ev.run.max_friction_use));
  CHECK_NOTHROW(format_csv(ev.run));

  // standing on the ground at t = 0 is not a touchdown
  RunRecord rec = synth::hopping_run({0.5, 0.5}, t);
  std::size_t first = synth::at(rec, 0.6);
  rec.samples.erase(rec.samples.begin(), rec.samples.begin() + static_cast<long>(first));
  RunEvaluation st = evaluate_run(rec, t, EvalParams{});
  CHECK(st.run.hops == 2);
  CHECK(st.strides.size() == 1);
}

TEST_CASE("evaluate: report recomputes the stride columns exactly from strides.csv", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain(2000);
  // 120 chaotic-looking strides: logistic map scaled into 0.3..0.7 m
  std::vector<double> lengths;
  double x = 0.3;
  for (int i = 0; i < 120; ++i) lengths.push_back(0.3 + 0.4 * (x = 4 * x * (1 - x)));
  synth::Gait g;
  g.stance_s = 0.1;
  g.flight_s = 0.2;
  RunEvaluation ev = evaluate_run(synth::hopping_run(lengths, t, g), t, EvalParams{});
  REQUIRE(ev.strides.size() == 120);
  CHECK(std::isfinite(ev.run.stride_lyapunov));
  CHECK(std::isfinite(ev.run.stride_sampen));
  CHECK(ev.run.chaotic == 1);
  // through the CSV and back
  std::vector<StrideRow> parsed;
  for (const StrideRow& s : ev.strides) parsed.push_back(parse_stride_row(format_csv(s), "strides.csv"));
  std::reverse(parsed.begin(), parsed.end());
  RunRow again = ev.run;
  again.stride_cv = again.stride_lyapunov = again.stride_sampen = NAN;
  again.chaotic = -1;
  recompute_stride_metrics(again, parsed, EvalParams{});
  CHECK(format_csv(again) == format_csv(ev.run));
}

TEST_CASE("evaluate: a run whose state turns NaN still evaluates and formats", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5, 0.5, 0.5}, t);
  // from 2.0 s on every position is NaN, contact and slipping flags still set
  for (std::size_t i = synth::at(rec, 2.0); i < rec.samples.size(); ++i) {
    ServoSample& s = rec.samples[i];
    s.hip_x = s.hip_y = s.foot_x = s.foot_y = NAN;
    s.slip_speed = 1.0f;
    s.fn = NAN;
    s.flags |= kArmTouch;
  }
  rec.end.outcome = Outcome::sim_error;
  rec.end.cause = FallCause::sim_error;
  rec.end.fall_time_s = 3.0;
  rec.end.fall_x_m = NAN;
  rec.end.sim_time_s = NAN;
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  CHECK(ev.strides.size() == 1);  // the touchdown at 2.2 s has no finite x: it ends the stride series
  CHECK(ev.run.sim_time_s == rec.samples.back().t);
  CHECK_NOTHROW(format_csv(ev.run));
  for (const StrideRow& s : ev.strides) CHECK_NOTHROW(format_csv(s));
  for (const EventRow& e : ev.events) {
    CHECK_NOTHROW(format_csv(e));
    if (std::isnan(e.x_m)) CHECK(e.segment == -1);
  }
  REQUIRE(count_type(ev, "arm_touch") == 1);
  CHECK(format_csv(*first_of(ev, "arm_touch")).find(",,-1,arm_touch,") != std::string::npos);
}

TEST_CASE("evaluate: a touchdown on an obstacle has a level slope", "[eval][evaluate]") {
  Terrain t = synth::sloped_terrain(0.1);
  RunRecord rec = synth::hopping_run({0.5, 0.5}, t);
  for (std::size_t i = synth::at(rec, 1.4); i < synth::at(rec, 1.6); ++i) rec.samples[i].flags |= kObstacle;
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  REQUIRE(ev.strides.size() == 2);
  CHECK(ev.strides[0].slope_deg == Approx(0.1 * 180 / kPi));
  CHECK(ev.strides[1].slope_deg == 0.0);
}

TEST_CASE("evaluate: a bounce shorter than min_flight_s is no hop", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5, 0.5, 0.5}, t);
  // the foot leaves the ground for 40 ms early in the second stance (1.4 .. 1.6 s)
  for (std::size_t i = synth::at(rec, 1.42); i < synth::at(rec, 1.46); ++i)
    rec.samples[i].flags &= static_cast<std::uint8_t>(~kFootContact);
  EvalParams p;
  RunEvaluation ev = evaluate_run(rec, t, p);
  CHECK(ev.run.hops == 4);
  REQUIRE(ev.strides.size() == 3);
  CHECK(ev.strides[1].t_touchdown_s == Approx(1.4).margin(1e-9));
  CHECK(ev.strides[1].period_s == Approx(0.8).margin(1e-9));
  // counted as a hop when bounces are allowed
  p.min_flight_s = 0.02;
  RunEvaluation b = evaluate_run(rec, t, p);
  CHECK(b.run.hops == 5);
  CHECK(b.strides[1].period_s == Approx(0.06).margin(1e-9));
}

TEST_CASE("evaluate: the same record gives byte-identical rows", "[eval][evaluate]") {
  Terrain t = synth::flat_terrain(2000);
  std::vector<double> lengths;
  double x = 0.2;
  for (int i = 0; i < 80; ++i) lengths.push_back(0.3 + 0.4 * (x = 3.9 * x * (1 - x)));
  RunRecord rec = synth::hopping_run(lengths, t);
  for (std::size_t i = 0; i < rec.samples.size(); i += 997) rec.samples[i].slip_speed = 0.3f;
  auto text = [&](const RunEvaluation& ev) {
    std::string s = format_csv(ev.run);
    for (const StrideRow& r : ev.strides) s += format_csv(r);
    for (const EventRow& e : ev.events) s += format_csv(e);
    return s;
  };
  std::string a = text(evaluate_run(rec, t, EvalParams{})), b = text(evaluate_run(rec, t, EvalParams{}));
  CHECK(a == b);
  // another variant name changes only the surrogate seed, never the lengths
  rec.variant = "other";
  RunEvaluation c = evaluate_run(rec, t, EvalParams{});
  CHECK(c.run.stride_cv == evaluate_run(synth::hopping_run(lengths, t), t, EvalParams{}).run.stride_cv);
}
