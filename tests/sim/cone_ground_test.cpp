// cone_ground_test.cpp: the friction cone held at the ground contact, where friction acts (runs.csv
// cone_excess_share): at K 0.10 on wet ice and at K 0.5 on flat clay and a 12 deg clay hill, every
// foot, 60 s; and at K 0.30 on the hill, where only the layer holds it.
#include <catch2/catch.hpp>

#include <cmath>
#include <utility>
#include <vector>

#include "eval/evaluate.h"
#include "sim/simulation.h"
#include "tests/sim/sim_setup.h"

using namespace hop;

namespace {

// the first terrain of data/scenarios/wet-ice.toml (seed 2026): flat patches of static friction
// 0.2-0.3, sliding friction half of it, as terrains/T0000.csv lists them (end x, mu_s)
Terrain wet_ice() {
  const std::vector<std::pair<double, double>> patches = {
      {8.000000, 0.290605},  {14.889532, 0.251140}, {17.732159, 0.202155}, {26.643169, 0.260717},
      {30.838531, 0.286011}, {39.200617, 0.274476}, {43.489542, 0.228558}, {46.077636, 0.259612},
      {52.380894, 0.282321}, {61.080588, 0.248228}, {63.720671, 0.230676}, {66.502718, 0.244473},
      {68.854230, 0.268370}, {72.119555, 0.220559}, {77.998161, 0.215015}, {83.822450, 0.278651},
      {87.335257, 0.266435}, {96.459751, 0.267215}, {98.630406, 0.236601}, {100.000000, 0.289605}};
  Terrain t;
  t.terrain_class = "slippery";
  double x0 = 0;
  for (const auto& [x1, mu_s] : patches) {
    Segment s;
    s.x0 = x0;
    s.x1 = x1;
    s.material.mu_s = mu_s;
    s.material.mu_k = 0.5 * mu_s;
    s.material.restitution = 0.065231;
    s.material.stiffness = 227755.8;
    s.material.damping = 2000.0;
    t.segments.push_back(s);
    x0 = x1;
  }
  t.start_x = 3;
  return t;
}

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
