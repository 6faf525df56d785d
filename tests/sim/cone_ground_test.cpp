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
double cone_excess(const Terrain& t, Foot foot, double k, bool layer = true, void (*more)(ControllerParams&) = nullptr) {
  SimSetup s = sim_setup(default_setup(60), foot);
  s.controller.friction_estimate = k;
  s.controller.anti_slip = layer;
  if (more) more(s.controller);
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
  // of the loaded time and the hopper falls on the ascent after 12-17 s (too little torque to
  // balance); without the layer it climbs and its ground force leaves that cone in 3.7-7.9 % of the
  // loaded time. With the layer: B 0.03 %, C 0 %, A 3.4 % — A's at its liftoffs on the ascent
  // (the leg's load cell falls faster than the ground's force as the leg reaches full extension)
  // and in the clipped 60-100 N·m of its last second before the fall, whose leg inertia the
  // massless model leaves out (Dec 24; until then, with the layer blind to the foot's torque, the
  // hopper fell within 5 s, before the hill: A 1.25 %, B 0.10 %, C 0 %). The layer at least halves it
  const Terrain hill = hill_12deg();
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    INFO("foot " << foot_letter(foot));
    const double on = cone_excess(hill, foot, 0.30), off = cone_excess(hill, foot, 0.30, false);
    CHECK(off >= 0.03);
    CHECK(on <= 0.5 * off);
    CHECK(on <= 0.05);
  }
}

TEST_CASE("sim: counting the foot's torque keeps foot C's held stances inside the cone on wet ice", "[sim][cone]") {
  ode_init_process();
  ode_init_thread();
  // With ground-speed matching C lands holding, so its whole stance must fit the cone. Its sprung
  // toe pushes down with 2.2-3.1 N·m (6 N·m/rad, 0.45 rad of preload), which turns the ground force
  // backwards by 0.01-0.02 at 200 N: a layer blind to it held the ratio on its own bound and the
  // ground saw 0.10-0.15 (1 ms trace, wet-ice terrain 0, Dec 24). Measured on this terrain: 8.1 % of
  // the loaded time outside the cone without the foot's torque (before Dec 24), 1.2 % with it
  const Terrain ice = wet_ice();
  auto matching = [](ControllerParams& c) { c.ground_speed_matching = true; };
  auto blind = [](ControllerParams& c) {
    c.ground_speed_matching = true;
    c.anti_slip_foot_moment = false;
  };
  const double with = cone_excess(ice, Foot::C, 0.10, true, matching);
  const double without = cone_excess(ice, Foot::C, 0.10, true, blind);
  INFO("foot C, matching, K 0.10: " << 100 * with << " % with the foot's torque, " << 100 * without << " % without");
  CHECK(with <= 0.02);
  CHECK(without >= 0.05);
}
