// touchdown_test.cpp: ground-speed matching in whole runs — the foot's speed over the ground at
// touchdown and the touchdown skids on wet ice, with the leg swung back and without, every foot.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "eval/evaluate.h"
#include "sim/simulation.h"
#include "tests/sim/sim_setup.h"

using namespace hop;

namespace {

Terrain flat_ground(double mu_s, double mu_k) {
  Terrain t;
  t.terrain_class = "flat";
  Segment s;
  s.x0 = -5;
  s.x1 = 200;
  s.material.mu_s = mu_s;
  s.material.mu_k = mu_k;
  t.segments.push_back(s);
  t.start_x = 0;
  return t;
}

struct Landings {
  double median_foot_vx = 0;  ///< m/s, the ankle's horizontal speed over the last 3 ms before touchdown
  int hops = 0, skids = 0;
  bool fell = false;
};

Landings landings(const Terrain& t, Foot foot, bool matching) {
  SimSetup s = sim_setup(default_setup(12), foot);
  // the cone of K 0.10 held with the layer's margin in the half-angle: tan(atan K - 0.01) = 0.10
  s.controller.friction_estimate = 0.1101;
  s.controller.ground_speed_matching = matching;
  RunOptions opt;
  opt.trace_period_s = 0.001;
  const RunResult r = simulate_run(t, s, opt);
  Landings l;
  l.fell = r.record.end.outcome != Outcome::completed;
  std::vector<double> vx;
  const std::vector<TraceSample>& tr = r.trace;
  // a landing: the first contact after flight that carries the touchdown load within 10 ms (C's toe
  // also brushes the ground just after liftoff, under 10 N, at the swinging leg's speed)
  for (std::size_t i = 3; i + 10 < tr.size(); ++i) {
    const double dt = tr[i - 1].t - tr[i - 3].t;
    bool loads = false;
    for (std::size_t j = i; j <= i + 10; ++j) loads = loads || tr[j].fn > s.controller.touchdown_load;
    if (tr[i - 1].fn == 0 && tr[i].fn > 0 && loads && tr[i].t > 1 && dt > 0)
      vx.push_back((tr[i - 1].ankle[0] - tr[i - 3].ankle[0]) / dt);
  }
  std::sort(vx.begin(), vx.end());
  if (!vx.empty()) l.median_foot_vx = vx[vx.size() / 2];
  const RunEvaluation ev = evaluate_run(r.record, t, EvalParams{});
  l.hops = ev.run.hops;
  l.skids = ev.run.skid_events;
  return l;
}

}  // namespace

TEST_CASE("sim: with ground-speed matching the foot lands slower and skids on wet ice a third as often",
          "[sim][touchdown]") {
  ode_init_process();
  ode_init_thread();
  const Terrain ice = flat_ground(0.25, 0.125);
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    const Landings off = landings(ice, foot, false), on = landings(ice, foot, true);
    INFO("foot " << foot_name(foot) << ": foot speed at touchdown " << off.median_foot_vx << " -> "
                 << on.median_foot_vx << " m/s, skids " << off.skids << " -> " << on.skids << " in " << off.hops
                 << " / " << on.hops << " hops");
    REQUIRE_FALSE(off.fell);
    REQUIRE_FALSE(on.fell);
    REQUIRE(on.hops >= 12);
    // the body's speed without (0.77 / 1.01 / 0.81 m/s); with the leg swung back A, B and C land at
    // 0.002, 0.17 and 0.013 m/s, not swung backwards
    CHECK(off.median_foot_vx > 0.6);
    CHECK(on.median_foot_vx < 0.25 * off.median_foot_vx);
    CHECK(on.median_foot_vx > -0.1);
    // nearly every landing skids without; at most a third as many with
    CHECK(off.skids >= off.hops * 3 / 4);
    CHECK(3 * on.skids <= off.skids);
  }
}

TEST_CASE("sim: with ground-speed matching every foot keeps hopping 60 s on the wet-ice scenario's first terrain",
          "[sim][touchdown]") {
  ode_init_process();
  ode_init_thread();
  // before the placement inside the cone B fell there after 12 hops and C after 4: a touchdown under
  // the hip swept the stance out of the layer's cone (docs/controller.md, "Ground-speed matching")
  const Terrain ice = wet_ice();
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    SimSetup s = sim_setup(default_setup(60), foot);
    s.controller.friction_estimate = 0.10;
    s.controller.ground_speed_matching = true;
    const RunResult r = simulate_run(ice, s, RunOptions{});
    INFO("foot " << foot_letter(foot) << ": " << to_string(r.record.end.outcome) << " at " << r.record.end.sim_time_s
                 << " s");
    CHECK(r.record.end.outcome == Outcome::completed);
  }
}

TEST_CASE("sim: cone_placement without matching keeps B and C unclipped and on their feet on wet ice",
          "[sim][touchdown]") {
  ode_init_process();
  ode_init_thread();
  // the wet-ice scenario's first terrain at K 0.10, 60 s, the foot landing at the body's speed:
  // torque-limited stances A / B / C 23 / 48 / 20 and C falls after 29 hops without the placement;
  // 23 / 0 / 0 and no fall with it (Dec 24)
  const Terrain ice = wet_ice();
  auto run = [&ice](Foot foot, bool placement) {
    SimSetup s = sim_setup(default_setup(60), foot);
    s.controller.friction_estimate = 0.10;
    s.controller.cone_placement = placement;
    const RunResult r = simulate_run(ice, s, RunOptions{});
    return evaluate_run(r.record, ice, EvalParams{}).run;
  };
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    const RunRow off = run(foot, false), on = run(foot, true);
    INFO("foot " << foot_letter(foot) << ": torque-limited stances " << off.torque_limited_stances << " -> "
                 << on.torque_limited_stances << " in " << off.hops << " / " << on.hops << " hops, "
                 << to_string(off.outcome) << " -> " << to_string(on.outcome));
    CHECK(on.outcome == Outcome::completed);
    if (foot == Foot::A) continue;  // A's clipped stances are not the sweep's: all 23 stay
    CHECK(on.torque_limited_stances <= 2);
    CHECK(off.torque_limited_stances >= 10);
  }
}
