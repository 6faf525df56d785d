// cone_ground_test.cpp: the friction cone held at the ground contact, where friction acts (runs.csv
// cone_excess_share): at K 0.10 on wet ice and at K 0.5 on flat clay and a 12 deg clay hill, every
// foot, 60 s; and at K 0.30 on the hill, where only the layer holds it.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "eval/evaluate.h"
#include "sim/simulation.h"
#include "tests/sim/sim_setup.h"

using namespace hop;

namespace {

// the share of the loaded time outside the layer's own cone at the ground, as runs.csv has it (with
// the layer off: outside the cone it would have held)
double cone_excess(const Terrain& t, Foot foot, double k, bool layer = true) {
  SimSetup s = sim_setup(default_setup(60), foot);
  s.controller.friction_estimate = k;
  s.controller.anti_slip = layer;
  const RunResult r = simulate_run(t, s, RunOptions{});
  const RunEvaluation ev = evaluate_run(r.record, t, EvalParams{});
  REQUIRE(ev.run.loaded_s > 0.5);
  return ev.run.cone_excess_share;
}

}  // namespace

TEST_CASE("sim: at K 0.10 on wet ice the cone holds at the ground within 1 % of the loaded time, every foot",
          "[sim][cone]") {
  ode_init_process();
  ode_init_thread();
  const Terrain ice = wet_ice();
  // without the margin in the cone's half-angle (the feet's ground-angle error under load) the
  // ratio rides the bound 2-4 % above K in mid-stance: A 3.4 %, B 4.3 %, C 3.6 % (Dec 24)
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    INFO("foot " << foot_letter(foot));
    CHECK(cone_excess(ice, foot, 0.10) <= 0.01);
  }
}

TEST_CASE("sim: at K 0.5 on flat clay and a 12 deg clay hill the cone holds at the ground within 1 %, every foot",
          "[sim][cone]") {
  ode_init_process();
  ode_init_thread();
  // a check that the layer does no harm: at K 0.5 on clay the controller hardly asks for more, so
  // this holds with the layer off too (0-0.19 %, Dec 24); the case below is the one that needs it
  const Terrain flat = clay({{-5, 0}, {100, 0}}, "flat"), hill = hill_12deg();
  for (const Terrain* t : {&flat, &hill}) {
    for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
      INFO(t->terrain_class << ", foot " << foot_letter(foot));
      CHECK(cone_excess(*t, foot, 0.5) <= 0.01);
    }
  }
}

TEST_CASE("sim: at K 0.30 on a 12 deg clay hill only the layer holds the cone at the ground, every foot",
          "[sim][cone]") {
  ode_init_process();
  ode_init_thread();
  // tan 12 deg = 0.21 leaves the layer a narrow cone: it clips the balance torque in about a fifth
  // of the loaded time and the hopper falls within 5 s (too little torque to balance), having held
  // the cone within 2 % of its loaded time (A 1.25 %, B 0.10 %, C 0.00 %); without the layer it
  // climbs and its ground force leaves that cone in 3.7-7.9 % (Dec 24). The rest of the excess with
  // the layer on is at touchdown, where the foot's ground-angle estimate still lags the slope.
  const Terrain hill = hill_12deg();
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    INFO("foot " << foot_letter(foot));
    CHECK(cone_excess(hill, foot, 0.30) <= 0.02);
    CHECK(cone_excess(hill, foot, 0.30, false) >= 0.03);
  }
}
