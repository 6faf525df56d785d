// flight_step_test.cpp: the longer step of free flight (sim.flight_dt, sim/flight_step.cpp) — the
// clearance it is taken by, that every contact is still met at sim.dt, that the hop is the same, and
// that C's heel spring keeps its stiffness at any step.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "eval/evaluate.h"
#include "model/feet.h"
#include "sim/run.h"
#include "sim/simulation.h"
#include "tests/sim/sim_setup.h"
#include "test_bodies.h"

using namespace hop;
using hoptest::TestBody;
using hoptest::add_test_sphere;

namespace {

Segment segment(double x0, double y0, double x1, double y1) {
  Segment s;
  s.x0 = x0;
  s.y0 = y0;
  s.x1 = x1;
  s.y1 = y1;
  return s;
}

Terrain flat(double length) {
  Terrain t;
  t.terrain_class = "flat";
  t.segments.push_back(segment(-5, 0, length, 0));
  return t;
}

// flat to 3 m, a 15° descent of 4 m, a 10 cm box on the flat after it, flat to 40 m
Terrain varied() {
  Terrain t;
  t.terrain_class = "file";
  const double dx = 4 * std::cos(15 * M_PI / 180), dy = -4 * std::sin(15 * M_PI / 180);
  t.segments.push_back(segment(-5, 0, 3, 0));
  t.segments.push_back(segment(3, 0, 3 + dx, dy));
  t.segments.push_back(segment(3 + dx, dy, 40, dy));
  Obstacle o;
  o.x = 3 + dx + 2.0;
  o.width = 0.3;
  o.height = 0.1;
  t.obstacles.push_back(o);
  return t;
}

SimSetup setup(Foot foot, double duration, double flight_dt) {
  SimSetup c = default_setup(duration);
  c.sim.flight_dt = flight_dt;
  return sim_setup(c, foot);
}

// hop figures of a run: apex of the hip over each flight, touchdown times, mean speed
struct Hops {
  std::vector<double> apex, touchdowns;
  double speed = 0;
};

Hops hops(const RunRecord& r) {
  // stances as the evaluator finds them (debounced: 10 ms on, 50 ms off), in record periods
  Hops h;
  const std::vector<Stance> st = find_stances(r.samples, 10, 50);
  for (std::size_t k = 0; k < st.size(); ++k) {
    h.touchdowns.push_back(r.samples[st[k].touchdown].t);
    if (k + 1 == st.size()) break;
    double apex = 0;
    for (std::size_t i = st[k].liftoff; i < st[k + 1].touchdown; ++i)
      apex = std::max(apex, static_cast<double>(r.samples[i].hip_y));
    h.apex.push_back(apex);
  }
  const ServoSample& a = r.samples[r.samples.size() / 4];
  const ServoSample& b = r.samples.back();
  h.speed = (b.hip_x - a.hip_x) / (b.t - a.t);
  return h;
}

double mean(const std::vector<double>& v, std::size_t from) {
  double s = 0;
  for (std::size_t i = from; i < v.size(); ++i) s += v[i];
  return s / static_cast<double>(v.size() - from);
}

}  // namespace

TEST_CASE("sim: clearance is the gap a part could close within the horizon", "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat(10);
  Obstacle o;
  o.x = 1.0;
  o.width = 0.3;
  o.height = 0.5;
  t.obstacles.push_back(o);
  SimParams sp;
  SimWorld w(t, sp, SolverParams{});
  // a 5 cm ball with its centre 0.3 m up at x = 0: 0.25 m above the ground, far from the box
  TestBody b = add_test_sphere(w, 1.0, 0.05, 0.0, 0.3);
  CHECK(w.clearance(0.0) == Approx(0.25).margin(1e-9));
  // falling at 2 m/s: 10 ms closes 2 cm and the fall under gravity
  dBodySetLinearVel(b.body, 0, -2, 0);
  CHECK(w.clearance(0.01) == Approx(0.25 - 0.02 - 0.5 * sp.gravity * 1e-4).margin(1e-9));
  // beside the box (its left face at 0.85 m), lower than its top: the side gap counts
  dBodySetLinearVel(b.body, 0, 0, 0);
  dBodySetPosition(b.body, 0.7, 0.3, 0);
  CHECK(w.clearance(0.0) == Approx(0.85 - 0.75).margin(1e-9));
  // a spinning part reaches further: 10 rad/s over the box's corner distance from the centre
  dBodySetAngularVel(b.body, 0, 0, 10);
  CHECK(w.clearance(0.01) < w.clearance(0.0) - 0.01 * 10 * 0.05);
}

TEST_CASE("sim: a flight step is taken only clear of everything, and every contact is met at sim.dt",
          "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  const Terrain t = varied();
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    INFO("foot " << foot_letter(foot));
    const SimSetup su = setup(foot, 30, 0.005);
    SimRun run(t, su, RunOptions{});
    long flight = 0, base = 0, contacts_after_flight = 0, touching = 0;
    double prev_dt = su.sim.dt, worst_flight_gap = 1e9;
    while (run.harness_step()) {
      const bool long_step = run.w.last_dt > su.sim.dt * 1.5;
      if (long_step) {
        ++flight;
        CHECK(run.w.last_dt <= su.sim.flight_dt + 1e-12);
        worst_flight_gap = std::min(worst_flight_gap, run.w.clearance(0.0));
      } else {
        ++base;
      }
      if (run.w.n_contacts > 0) {
        ++touching;
        if (long_step || prev_dt > su.sim.dt * 1.5) ++contacts_after_flight;
      }
      prev_dt = run.w.last_dt;
    }
    // flight steps were taken, every one ended clear by the margin, and no contact came in or
    // straight after one
    CHECK(flight > 500);
    CHECK(touching > 1000);
    CHECK(worst_flight_gap > su.sim.flight_margin_m);
    CHECK(contacts_after_flight == 0);
    // every sample in contact is a sample of one step of sim.dt
    for (const ServoSample& s : run.state.result.record.samples)
      if (s.flags & kFootContact) CHECK(s.steps == 1);
  }
}

TEST_CASE("sim: the flight step leaves the hop on flat clay as it was, in far fewer steps", "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  const Terrain t = flat(60);
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    INFO("foot " << foot_letter(foot));
    RunResult fine = simulate_run(t, setup(foot, 20, 0.0), RunOptions{});
    RunResult coarse = simulate_run(t, setup(foot, 20, 0.005), RunOptions{});
    REQUIRE(fine.record.end.outcome == Outcome::completed);
    REQUIRE(coarse.record.end.outcome == Outcome::completed);
    const Hops a = hops(fine.record), b = hops(coarse.record);
    REQUIRE(a.apex.size() > 20);
    REQUIRE(b.apex.size() > 20);
    // the same hop: apex within 3 mm, period within 1 %, speed within 2 %
    CHECK(mean(b.apex, 3) == Approx(mean(a.apex, 3)).margin(0.003));
    const double pa = (a.touchdowns.back() - a.touchdowns[3]) / static_cast<double>(a.touchdowns.size() - 4);
    const double pb = (b.touchdowns.back() - b.touchdowns[3]) / static_cast<double>(b.touchdowns.size() - 4);
    CHECK(pb == Approx(pa).epsilon(0.01));
    CHECK(b.speed == Approx(a.speed).epsilon(0.02));
    // in at most 60 % of the physics steps (samples)
    CHECK(coarse.record.samples.size() < 0.6 * fine.record.samples.size());
  }
}

TEST_CASE("sim: a flight step turns the leg under a steady hip torque as fine steps do", "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  // 50 ms (one controller tick) of a steady 20 N m hip torque, 5 m above flat clay, in 10 steps of
  // 5 ms and in 500 of 0.1 ms. Semi-implicit Euler alone overshoots the turn by h/t = 10 % at 5 ms.
  struct Pose {
    double hip_angle, com_y, hip_gap;
  };
  const Terrain ground = flat(10);  // a run keeps a reference to its terrain
  auto turn = [&ground](double h, int n, bool flight) {
    SimRun run(ground, setup(Foot::A, 1, 0.005), RunOptions{});
    HopperModel& m = run.w.model;
    translate_hopper(m, 0, 5.0);
    dBodyID bodies[kMaxHopperBodies];
    const int nb = hopper_bodies(m, bodies);
    for (int i = 0; i < nb; ++i) dBodySetLinearVel(bodies[i], 0, 0, 0);
    const double a0 = body_angle(m.upper) - body_angle(m.body);
    for (int k = 0; k < n; ++k) {
      actuate(run.model, run.w, run.state, 20.0, 0.0);
      run.w.physics_step(h, flight);
    }
    Pose p;
    p.hip_angle = body_angle(m.upper) - body_angle(m.body) - a0;
    double mass = 0, my = 0;
    for (int i = 0; i < nb; ++i) {
      dMass dm;
      dBodyGetMass(bodies[i], &dm);
      mass += dm.mass;
      my += dm.mass * dBodyGetPosition(bodies[i])[1];
    }
    p.com_y = my / mass;
    // the hip as the body and as the upper leg place it: the joint still holds
    dVector3 hb, hu;
    dBodyGetRelPointPos(m.body, 0, m.hip_in_body_y, 0, hb);
    dBodyGetRelPointPos(m.upper, 0, m.hip_in_upper_y, 0, hu);
    p.hip_gap = std::hypot(hb[0] - hu[0], hb[1] - hu[1]);
    return p;
  };
  const Pose fine = turn(1e-4, 500, false), coarse = turn(0.005, 10, true);
  REQUIRE(std::fabs(fine.hip_angle) > 0.05);
  CHECK(coarse.hip_angle == Approx(fine.hip_angle).epsilon(0.01));
  // the centre of mass falls g t^2 / 2 as in the fine steps (1.2 cm), to 0.1 mm
  CHECK(coarse.com_y == Approx(fine.com_y).margin(1e-4));
  // the hip holds as well as ODE's own 5 ms step holds it (0.1 mm, pulled back by the joint's ERP);
  // a turn about any point but the hip would open it by millimetres
  CHECK(coarse.hip_gap < 2e-4);
  CHECK(fine.hip_gap < 1e-5);
}

TEST_CASE("sim: C's heel spring has the same stiffness and damping at every step", "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  const Terrain t = flat(10);
  const SimSetup su = setup(Foot::C, 1, 0.0);
  SimRun run(t, su, RunOptions{});
  HopperModel& m = run.w.model;
  REQUIRE(m.heel_slider);
  for (double h : {0.0005, 0.001, 0.005}) {
    INFO("step " << h);
    tune_soft_joints(&m, h);
    // ODE's soft stop: a spring of erp / (h cfm) and a damper of (1 - erp) / cfm
    const double erp = dJointGetPistonParam(m.heel_slider, dParamStopERP);
    const double cfm = dJointGetPistonParam(m.heel_slider, dParamStopCFM);
    CHECK(erp / (h * cfm) == Approx(su.feet.C.heel_stiffness).epsilon(1e-9));
    CHECK((1 - erp) / cfm == Approx(su.feet.C.heel_damping).epsilon(1e-9));
  }
  // a step of another length retunes it before stepping
  run.w.physics_step(0.005, true);
  CHECK(m.tuned_dt == 0.005);
  run.w.physics_step();
  CHECK(m.tuned_dt == su.sim.dt);
}

TEST_CASE("sim: a sample counts every period of a flight step: 400 of them at sim.dt 20 us", "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  SimSetup c = default_setup(2);
  c.sim.dt = 2e-5;
  c.sim.flight_dt = 0.008;  // 400 periods: more than a byte holds
  RunResult r = simulate_run(flat(30), sim_setup(c, Foot::A), RunOptions{});
  REQUIRE(r.record.end.outcome == Outcome::completed);
  long periods = 0;
  int longest = 0;
  for (const ServoSample& s : r.record.samples) {
    periods += s.steps;
    longest = std::max(longest, static_cast<int>(s.steps));
  }
  CHECK(longest == 400);
  // the samples' periods add up to the run's time
  CHECK(static_cast<double>(periods) * c.sim.dt == Approx(r.record.end.sim_time_s).margin(1e-9));
}

TEST_CASE("sim: a landing is stepped in substeps, and the sensors read the servo period's mean force",
          "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  const Terrain t = flat(30);
  struct Landing {
    long physics_steps, samples, touchdowns;
    double peak_fn, deepest;
  };
  auto land = [&t](int substeps) {
    SimSetup c = default_setup(6);
    c.sim.touchdown_substeps = substeps;
    c.sim.slide_substeps = 1;  // the landing's substeps alone
    const RunResult r = simulate_run(t, sim_setup(c, Foot::A), RunOptions{});
    REQUIRE(r.record.end.outcome == Outcome::completed);
    Landing l{r.record.end.physics_steps, static_cast<long>(r.record.samples.size()), 0, 0, 0};
    l.touchdowns = static_cast<long>(find_stances(r.record.samples, 10, 50).size());
    for (const ServoSample& s : r.record.samples) {
      l.peak_fn = std::max(l.peak_fn, static_cast<double>(s.fn));
      l.deepest = std::max(l.deepest, static_cast<double>(s.penetration));
    }
    return l;
  };
  const Landing one = land(1), two = land(2), four = land(4);
  // without substeps every sample is one physics step; with them each landing adds its substeps:
  // the step in which the foot can come to touch and the first 10 ms of contact, (k - 1) per period
  CHECK(one.physics_steps == one.samples);
  REQUIRE(two.touchdowns >= 5);
  const double extra_per_landing = static_cast<double>(two.physics_steps - two.samples) / two.touchdowns;
  CHECK(extra_per_landing >= 10);
  CHECK(extra_per_landing <= 20);
  CHECK(four.physics_steps - four.samples == Approx(3 * (two.physics_steps - two.samples)).epsilon(0.2));
  // the sensed force is the period's mean, so its peak is the same at any substep count (the last
  // substep alone would read the sharpest part of the impact: 0.9 kN at 2, 1.5 kN at 4 substeps)
  CHECK(two.peak_fn == Approx(four.peak_fn).epsilon(0.02));
  CHECK(one.peak_fn == Approx(two.peak_fn).epsilon(0.05));
  // the penetration converges with the substeps (2.9 mm in steps of 1 ms, 1.7 mm in substeps)
  CHECK(two.deepest == Approx(four.deepest).margin(3e-4));
  CHECK(two.deepest < one.deepest);
}

TEST_CASE("sim: with sim.slide_substeps a step after a loaded slip or near-slip is substepped, a light skid's is not",
          "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  // a slippery flat (the paper's 0.20 / 0.10): every touchdown skids, and the stance slides under load
  Terrain ice = flat(30);
  ice.segments[0].material.mu_s = 0.2;
  ice.segments[0].material.mu_k = 0.1;
  const Terrain clay = flat(30);
  auto steps = [](const Terrain& t, Foot foot, int substeps, double load, double near_limit, double k = 0.08) {
    SimSetup c = default_setup(6);
    c.controller.friction_estimate = k;
    c.controller.anti_slip_margin = 0;  // the layer holds K's own cone: a holding stance uses up to K / mu of its bound
    c.sim.slide_substeps = substeps;
    c.sim.slide_load = load;
    c.sim.slide_near_limit = near_limit;
    const RunResult r = simulate_run(t, sim_setup(c, foot), RunOptions{});
    REQUIRE(r.record.end.outcome == Outcome::completed);
    return r.record.end.physics_steps;
  };
  // wet ice, 0.10 / 0.10: with K = 0.08 a stance that holds uses up to 0.8 of its friction bound
  Terrain wet_ice = flat(30);
  wet_ice.segments[0].material.mu_s = 0.1;
  wet_ice.segments[0].material.mu_k = 0.1;
  // on by default: 8 substeps above 20 N, a holding part counted from 0.75 of its friction bound
  CHECK(SimParams{}.slide_substeps == 8);
  CHECK(SimParams{}.slide_load == 20.0);
  CHECK(SimParams{}.slide_near_limit == 0.75);
  const long ice_off = steps(ice, Foot::A, 1, 20, 1), ice_on = steps(ice, Foot::A, 8, 20, 1);
  INFO("foot A on ice: " << ice_off << " physics steps without, " << ice_on << " with slide substeps");
  // a load above any stance's is the same as off, step for step
  CHECK(steps(ice, Foot::A, 8, 1e6, 0.75) == ice_off);
  // the sliding stances are split into 8: 7 more physics steps per period of a loaded slide (2 351
  // more in these 6 s, about 30 ms of each stance)
  CHECK(ice_on - ice_off > 1000);
  // on wet ice the stance holds near its bound: counting a holding part from 0.75 of it adds the
  // steps where a slip may start (1 254 more than the sliding parts alone), and counting every
  // loaded part adds the rest of the stance (10 000 more)
  const long wet_sliding = steps(wet_ice, Foot::A, 8, 20, 1), wet_near = steps(wet_ice, Foot::A, 8, 20, 0.75),
             wet_all = steps(wet_ice, Foot::A, 8, 20, 0);
  INFO("foot A on wet ice, physics steps: sliding parts " << wet_sliding << ", from 0.75 of the bound " << wet_near
                                                          << ", every loaded part " << wet_all);
  CHECK(wet_near - wet_sliding > 500);
  CHECK(wet_all - wet_near > 5000);
  // on clay the stance sticks; B's probe tip slides there, lightly, and is not substepped
  const long clay_off = steps(clay, Foot::B, 1, 20, 1), clay_on = steps(clay, Foot::B, 8, 20, 1);
  INFO("foot B on clay: " << clay_off << " physics steps without, " << clay_on << " with slide substeps");
  CHECK(clay_on - clay_off < (ice_on - ice_off) / 10);
  CHECK(steps(clay, Foot::B, 8, 0, 1) - clay_off > clay_on - clay_off);
}

TEST_CASE("sim: the joint readings shared within a step are the present state's", "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  // SimWorld::joints is read once after each step and reused by the sensors, the springs, the leg
  // force and the foot stop motor; a step, or bodies set outside one (state_set), reads it again
  const Terrain ground = flat(10);
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    INFO("foot " << foot_letter(foot));
    SimRun run(ground, setup(foot, 1, 0.005), RunOptions{});
    HopperModel& m = run.w.model;
    auto matches_state = [&m](const SimWorld::JointReadings& j) {
      return j.foot_deflection == foot_joint_deflection(m) && j.leg_x == dJointGetPistonPosition(m.slider) &&
             j.leg_rate == dJointGetPistonPositionRate(m.slider);
    };
    CHECK(matches_state(run.w.joints()));
    const double x0 = run.w.joints().leg_x;
    for (int k = 0; k < 300; ++k) run.harness_step();  // flight, a landing, stance
    CHECK(matches_state(run.w.joints()));
    CHECK(run.w.joints().leg_x != x0);
    // turn the foot and push the leg outside a step
    const dReal* q = dBodyGetQuaternion(m.foot_body);
    const double half = 0.5 * 0.2, c = std::cos(half), s = std::sin(half);
    const dQuaternion turned = {q[0] * c - q[3] * s, 0, 0, q[3] * c + q[0] * s};
    dBodySetQuaternion(m.foot_body, turned);
    const dReal* v = dBodyGetLinearVel(m.lower);
    dBodySetLinearVel(m.lower, v[0], v[1] + 0.5, 0);
    run.w.state_set();
    CHECK(matches_state(run.w.joints()));
  }
}

TEST_CASE("sim: remove_drift puts a body that left the plane back into it", "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  // the hopper's own forces keep z, vz, wx and wy exactly 0; remove_drift sets only what is not
  const Terrain ground = flat(10);
  SimRun run(ground, setup(Foot::A, 1, 0.005), RunOptions{});
  HopperModel& m = run.w.model;
  const dReal* p = dBodyGetPosition(m.lower);
  const double x = p[0], y = p[1];
  dBodySetPosition(m.lower, x, y, 0.01);
  dBodySetLinearVel(m.lower, 0.3, -0.2, 0.1);
  dBodySetAngularVel(m.lower, 0.2, -0.1, 1.5);
  dBodySetPosition(m.body, dBodyGetPosition(m.body)[0], dBodyGetPosition(m.body)[1], -0.0);
  remove_drift(m);
  p = dBodyGetPosition(m.lower);
  const dReal* v = dBodyGetLinearVel(m.lower);
  const dReal* w = dBodyGetAngularVel(m.lower);
  CHECK(p[0] == x);
  CHECK(p[1] == y);
  CHECK(p[2] == 0);
  CHECK(v[0] == 0.3);
  CHECK(v[1] == -0.2);
  CHECK(v[2] == 0);
  CHECK(w[0] == 0);
  CHECK(w[1] == 0);
  CHECK(w[2] == 1.5);
  CHECK_FALSE(std::signbit(dBodyGetPosition(m.body)[2]));  // -0 is set to +0 too
}

TEST_CASE("sim: a leg shortened in flight is let out again by touchdown, at sim.dt", "[sim][flight]") {
  ode_init_process();
  ode_init_thread();
  const Terrain t = flat(60);
  SimSetup full = setup(Foot::C, 15, 0.005);
  SimSetup shortened = full;
  shortened.controller.flight_shortening_m = 0.05;
  RunOptions traced;
  traced.trace_period_s = full.sim.dt;
  const RunResult a = simulate_run(t, full, traced);
  const RunResult b = simulate_run(t, shortened, traced);
  REQUIRE(a.record.end.outcome == Outcome::completed);
  REQUIRE(b.record.end.outcome == Outcome::completed);
  // each flight's shortest leg (while the foot touches nothing), and the leg where the ground force
  // first passes 20 N after it
  struct Flight {
    double shortest = 1e9, at_touchdown = 0;
  };
  const auto flights = [](const RunResult& r) {
    std::vector<Flight> out;
    Flight f;
    bool air = false;
    for (const TraceSample& s : r.trace) {
      if (s.fn <= 0) air = true;
      if (air && s.fn <= 0) f.shortest = std::min(f.shortest, s.leg_length);
      if (air && s.fn > 20) {
        f.at_touchdown = s.leg_length;
        out.push_back(f);
        f = Flight{};
        air = false;
      }
    }
    return out;
  };
  const std::vector<Flight> fa = flights(a), fb = flights(b);
  REQUIRE(fb.size() > 10);
  // the flights after the run-up: held 5 cm shorter, out again by the touchdown as without it
  for (std::size_t k = 3; k < fb.size(); ++k) {
    INFO("flight " << k);
    CHECK(fb[k].shortest == Approx(full.hopper.leg_rest_length - 0.05).margin(0.003));
    CHECK(fb[k].at_touchdown > full.hopper.leg_rest_length - 0.005);
  }
  for (std::size_t k = 3; k < fa.size(); ++k) CHECK(fa[k].at_touchdown > full.hopper.leg_rest_length - 0.005);
  // the servo's damping is stiff for the longer step: every step is sim.dt
  const auto fine = [](const ServoSample& s) { return s.steps == 1; };
  CHECK(std::all_of(b.record.samples.begin(), b.record.samples.end(), fine));
  CHECK(!std::all_of(a.record.samples.begin(), a.record.samples.end(), fine));
}
