// joint_stops_test.cpp: the model's health on flat clay and a 12 deg clay hill, every foot, 60 s —
// the hop actuator pushes only while the foot carries load, no step carries a joint more than 2 mm
// past a stop, the leg's end of travel in at most 5 % of stances, the ground force at most 6 body
// weights; foot C torque-limited (Tb clipped a control period) in at most 10 % of its stances.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "eval/evaluate.h"
#include "model/feet.h"
#include "sim/run.h"
#include "sim/simulation.h"
#include "tests/sim/sim_setup.h"
#include "tests/sim/stance_figures.h"
#include "util/units.h"

using namespace hop;

namespace {

struct Health {
  int thrust_unloaded = 0;   ///< steps with hop thrust while the ground's normal force is below 20 N
  double max_overshoot = 0;  ///< m, the farthest any joint went past a stop after any step
  double weight_n = 0;       ///< N, the hopper's weight
  StanceFigures stances;
};

Health run_health(const Terrain& t, Foot foot) {
  RunOptions o;
  o.trace_period_s = 0.001;  // every physics step: stance_figures
  SimRun run(t, sim_setup(default_setup(60), foot), o);
  Health h;
  while (run.harness_step()) {
    const ServoSample& smp = run.state.result.record.samples.back();
    if (run.state.act.thrust > 0 && smp.fn < 20) ++h.thrust_unloaded;
    h.max_overshoot = std::max(h.max_overshoot, stop_overshoot(run.model, run.w, 0.0));
  }
  REQUIRE(run.state.result.record.end.outcome == Outcome::completed);
  h.stances = stance_figures(run.state.result, 0.1);
  h.weight_n = run.state.result.record.weight_n;
  return h;
}

}  // namespace

TEST_CASE("sim: on flat clay and a 12 deg hill no thrust unloaded, no joint 2 mm past a stop, every foot", "[sim]") {
  ode_init_process();
  ode_init_thread();
  const Terrain flat = clay({{-5, 0}, {80, 0}}, "flat"), hill = hill_12deg();
  for (const Terrain* t : {&flat, &hill}) {
    for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
      INFO(t->terrain_class << ", foot " << foot_letter(foot));
      const Health h = run_health(*t, foot);
      CHECK(h.thrust_unloaded == 0);
      CHECK(h.max_overshoot <= 0.002);
      const StanceFigures& f = h.stances;
      REQUIRE(f.stances > 50);
      CHECK(f.at_end_of_travel <= 0.05 * f.stances);
      CHECK(f.peak_fn <= 6.0 * h.weight_n);
    }
  }
}

namespace {

// the share of C's free flight (no contact) in which its toe hangs on the rope (within 0.01 rad)
double share_on_rope(const SimSetup& setup) {
  const Terrain flat = clay({{-5, 0}, {80, 0}}, "flat");
  SimRun run(flat, sim_setup(setup, Foot::C), RunOptions{});
  long flight = 0, on_rope = 0;
  while (run.harness_step()) {
    if (run.w.n_contacts > 0 || run.w.t < 1.0) continue;
    const double joint = foot_joint_angle(run.w.model, foot_joint_deflection(run.w.model));
    ++flight;
    if (std::fabs(joint + setup.feet.C.rope_limit) < 0.01) ++on_rope;
  }
  REQUIRE(flight > 100);
  return static_cast<double>(on_rope) / static_cast<double>(flight);
}

}  // namespace

TEST_CASE("sim: foot C's toe hangs on its taut rope in flight (the spring's rest angle beyond the rope)", "[sim]") {
  ode_init_process();
  ode_init_thread();
  SimSetup setup = default_setup(20);
  REQUIRE(setup.feet.C.toe_preload > setup.feet.C.rope_limit);
  CHECK(share_on_rope(setup) > 0.9);
  // the spring's rest angle inside the rope (the foot before Dec 23): the rope is slack, the toe swings
  setup.feet.C.toe_preload = 0.3;
  setup.feet.C.rope_limit = 0.45;
  CHECK(share_on_rope(setup) < 0.5);
}

TEST_CASE("sim: foot C is torque-limited in at most 10 % of its stances on flat clay (clipped a control period)",
          "[sim]") {
  ode_init_process();
  ode_init_thread();
  const Terrain flat = clay({{-5, 0}, {80, 0}}, "flat");
  const RunResult r = simulate_run(flat, sim_setup(default_setup(60), Foot::C), RunOptions{});
  REQUIRE(r.record.end.outcome == Outcome::completed);
  const auto share = [&](double min_clip_s) {
    EvalParams p;
    p.torque_limited_min_s = min_clip_s;
    const RunRow row = evaluate_run(r.record, flat, p).run;
    REQUIRE(row.hops > 50);
    return static_cast<double>(row.torque_limited_stances) / row.hops;
  };
  CHECK(share(EvalParams{}.torque_limited_min_s) <= 0.10);
  // any clip at all (the rule before Dec 23): a single 1 ms clip at touchdown counts, 17 of 79
  CHECK(share(0.0) > 0.15);
}
