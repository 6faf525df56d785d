// cone_test.cpp: the friction cone at the ground — the shares of loaded time outside the anti-slip
// layer's cone and out of any hip torque's reach, per run and pooled in the summary.
#include <catch2/catch.hpp>

#include <cmath>

#include "eval/csv.h"
#include "eval/evaluate.h"
#include "eval/summary.h"
#include "tests/eval/synthetic.h"

using namespace hop;

namespace {

// sets ft on the samples [t, t + ms) of the record
void push_sideways(RunRecord& rec, double t, int ms, float ft) {
  std::size_t i0 = synth::at(rec, t);
  for (std::size_t i = i0; i < i0 + static_cast<std::size_t>(ms); ++i) rec.samples[i].ft = ft;
}

}  // namespace

TEST_CASE("cone: excess while the foot holds and infeasible shares of the loaded time, with the layer's own K", "[eval][cone]") {
  Terrain t = synth::flat_terrain();
  // 4 stances of 200 loaded samples (Fn 200 N): 0.8 s loaded; K 0.1, so |Ft| > 20 N is outside
  RunRecord rec = synth::hopping_run({0.5, 0.5, 0.5}, t);
  for (ServoSample& s : rec.samples) s.k_used = 0.1f;
  push_sideways(rec, 0.61, 16, 30.0f);    // outside, first stance
  push_sideways(rec, 1.45, 50, 19.0f);    // inside, second stance
  push_sideways(rec, 3.05, 8, -25.0f);    // outside on the other side, fourth stance
  push_sideways(rec, 0.30, 40, 50.0f);    // in flight: not loaded, not counted
  push_sideways(rec, 2.21, 10, 40.0f);    // sliding (faster than eval.slip_speed): the ground's μk, not counted
  for (std::size_t i = synth::at(rec, 2.21); i < synth::at(rec, 2.22); ++i) rec.samples[i].slip_speed = -0.2f;
  push_sideways(rec, 2.22, 1, 40.0f);     // the step that ends the slide (slow at its end): μk through it, not counted
  rec.samples[synth::at(rec, 2.22)].slip_speed = -0.01f;
  for (std::size_t i = synth::at(rec, 2.25); i < synth::at(rec, 2.254); ++i) rec.samples[i].flags |= kConeInfeasible;
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  CHECK(ev.run.loaded_s == Approx(0.8).margin(1e-9));
  CHECK(ev.run.cone_excess_share == Approx(24.0 / 800).margin(1e-12));
  CHECK(ev.run.cone_infeasible_share == Approx(4.0 / 800).margin(1e-12));
  // the K of each sample: a larger K in the first stance takes its excess away
  for (std::size_t i = synth::at(rec, 0.6); i < synth::at(rec, 0.8); ++i) rec.samples[i].k_used = 0.2f;
  CHECK(evaluate_run(rec, t, EvalParams{}).run.cone_excess_share == Approx(8.0 / 800).margin(1e-12));
  // the columns as written
  std::string line = format_csv(ev.run);
  CHECK(line.substr(line.size() - 24) == ",0.03000,0.00500,0.8000\n");
}

TEST_CASE("cone: a run without loaded time has empty shares", "[eval][cone]") {
  Terrain t = synth::flat_terrain();
  RunRecord rec = synth::hopping_run({0.5}, t);
  for (ServoSample& s : rec.samples) s.flags &= static_cast<std::uint8_t>(~kFootContact);
  RunEvaluation ev = evaluate_run(rec, t, EvalParams{});
  CHECK(ev.run.loaded_s == 0.0);
  CHECK(std::isnan(ev.run.cone_excess_share));
  CHECK(std::isnan(ev.run.cone_infeasible_share));
}

TEST_CASE("cone: the summary pools the runs' shares by their loaded time", "[eval][cone]") {
  std::vector<RunRow> runs;
  RunRow a = synth::run_row(0, "flat", "A", "base", "completed");
  a.loaded_s = 1.0, a.cone_excess_share = 0.1, a.cone_infeasible_share = 0.0;
  RunRow b = synth::run_row(1, "hills", "A", "base", "completed");
  b.loaded_s = 3.0, b.cone_excess_share = 0.02, b.cone_infeasible_share = 0.01;
  RunRow none = synth::run_row(2, "hills", "A", "base", "fell");  // no loaded time: adds nothing
  none.loaded_s = 0.0;
  runs = {a, b, none};
  std::vector<SummaryRow> s = summarize(runs);
  const SummaryRow& all = s.back();
  REQUIRE(all.terrain_class == "all");
  CHECK(all.cone_excess_share == Approx((0.1 * 1 + 0.02 * 3) / 4));  // 0.04, not the runs' mean 0.06
  CHECK(all.cone_infeasible_share == Approx(0.03 / 4));
  // a run that does not know its loaded time (a batch written before the columns) leaves the group empty
  RunRow old = synth::run_row(3, "flat", "A", "base", "completed");
  runs.push_back(old);
  SummaryRow e = summarize(runs).back();
  CHECK(std::isnan(e.cone_excess_share));
  CHECK(std::isnan(e.cone_infeasible_share));
}
