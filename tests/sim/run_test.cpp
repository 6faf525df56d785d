// run_test.cpp: whole runs through simulate_run — hopping on flat clay with each foot, speed
// tracking, the anti-slip bound, determinism across threads, divergence as sim_error, trace output
// (a run's strobe picture: tests/batch/strobes_test.cpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

#include "sim/run.h"
#include "sim/simulation.h"
#include "tests/sim/sim_setup.h"
#include "tests/sim/stance_figures.h"

using namespace hop;

namespace {

Terrain flat_clay(double length = 200) {
  Terrain t;
  t.terrain_class = "flat";
  Segment s;
  s.x0 = -5;
  s.x1 = length;
  s.material.mu_s = 0.9;
  s.material.mu_k = 0.7;
  t.segments.push_back(s);
  t.start_x = 0;
  return t;
}

SimSetup config(double duration) { return default_setup(duration); }

// mean hip speed between t0 and the end of the run
double mean_speed(const RunRecord& r, double t0) {
  const ServoSample* a = nullptr;
  for (const ServoSample& s : r.samples)
    if (s.t >= t0) { a = &s; break; }
  if (!a) return 0;
  const ServoSample& b = r.samples.back();
  return (b.hip_x - a->hip_x) / (b.t - a->t);
}

int liftoffs(const RunRecord& r) {
  int n = 0;
  bool prev = false;
  for (const ServoSample& s : r.samples) {
    bool on = s.flags & kFootContact;
    if (prev && !on) ++n;
    prev = on;
  }
  return n;
}

}  // namespace

TEST_CASE("sim: each foot hops 60 s on flat clay without falling", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat_clay();
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    INFO("foot " << foot_letter(foot));
    RunResult r = simulate_run(t, sim_setup(config(60), foot), RunOptions{});
    CHECK(r.record.end.outcome == Outcome::completed);
    CHECK(r.record.end.sim_time_s == Approx(60.0).margin(0.002));
    // every 1 ms period of the 60 s is in the record: a sample a step, a flight step's for its periods
    long periods = 0;
    for (const ServoSample& s : r.record.samples) periods += s.steps;
    CHECK(periods == 60000);
    CHECK(r.record.samples.size() < 40000);
    CHECK(r.record.foot == foot);
    // about one hop a second, moving forward
    CHECK(liftoffs(r.record) >= 40);
    CHECK(mean_speed(r.record, 5) > 0.7);
  }
}

TEST_CASE("sim: the mean speed follows the desired speed", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat_clay();
  for (double v : {0.5, 1.5}) {
    for (Foot foot : {Foot::A, Foot::C}) {
      INFO("foot " << foot_letter(foot) << " desired " << v);
      SimSetup c = config(40);
      c.controller.desired_speed = v;
      RunResult r = simulate_run(t, sim_setup(c, foot), RunOptions{});
      REQUIRE(r.record.end.outcome == Outcome::completed);
      CHECK(mean_speed(r.record, 5) == Approx(v).epsilon(0.2));
    }
  }
}

TEST_CASE("sim: at the default K 0.9 no stance on flat clay reaches |Ft|/Fn = K", "[sim]") {
  ode_init_process();
  ode_init_thread();
  // the controller's own forces stay well inside the default cone: this holds with the layer's
  // clipping removed too (Dec 24), so it checks the hop, not the layer; the cases that need the
  // layer are in cone_ground_test.cpp and below
  Terrain t = flat_clay();
  for (Foot foot : {Foot::B, Foot::C}) {
    SimSetup c = config(30);
    RunResult r = simulate_run(t, sim_setup(c, foot), RunOptions{});
    REQUIRE(r.record.end.outcome == Outcome::completed);
    double K = c.controller.friction_estimate * c.controller.friction_share;
    int stance = 0, over = 0;
    for (const ServoSample& s : r.record.samples) {
      if (!(s.flags & kFootContact)) continue;
      ++stance;
      if (std::fabs(s.ft) > K * s.fn) ++over;
    }
    INFO("foot " << foot_letter(foot) << " stance samples " << stance);
    CHECK(stance > 1000);
    CHECK(over == 0);
  }
}

TEST_CASE("sim: the anti-slip layer clips Tb only when on and the foot is loaded", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat_clay();
  SimSetup c = config(20);
  c.controller.friction_estimate = 0.1;  // a timid estimate: the layer has to act
  RunResult on = simulate_run(t, sim_setup(c, Foot::C), RunOptions{});
  c.controller.anti_slip = false;
  RunResult off = simulate_run(t, sim_setup(c, Foot::C), RunOptions{});
  int clipped_on = 0, clipped_off = 0;
  for (const ServoSample& s : on.record.samples) {
    // clipped: the applied torque differs from the command (the bounds may even force a torque
    // of the other sign when the leg leans beyond the cone); unclipped: identical
    if (s.flags & kTbClipped) {
      ++clipped_on;
      CHECK(s.tb_applied != s.tb_cmd);
    } else {
      CHECK(s.tb_applied == s.tb_cmd);
    }
  }
  for (const ServoSample& s : off.record.samples) {
    if (s.flags & kTbClipped) ++clipped_off;
    CHECK(s.tb_applied == s.tb_cmd);
  }
  CHECK(clipped_on > 100);
  CHECK(clipped_off == 0);
}

TEST_CASE("sim: a run is deterministic sequentially and in 4 threads", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat_clay();
  SimSetup c = config(8);
  const Foot feet[4] = {Foot::A, Foot::B, Foot::C, Foot::C};
  std::uint64_t seq[4];
  for (int i = 0; i < 4; ++i) seq[i] = record_hash(simulate_run(t, sim_setup(c, feet[i]), RunOptions{}).record);
  // twice in a row
  CHECK(record_hash(simulate_run(t, sim_setup(c, Foot::A), RunOptions{}).record) == seq[0]);
  CHECK(seq[0] != seq[1]);
  // four at once
  std::uint64_t par[4] = {0, 0, 0, 0};
  std::thread th[4];
  for (int i = 0; i < 4; ++i)
    th[i] = std::thread([&, i] {
      ode_init_thread();
      par[i] = record_hash(simulate_run(t, sim_setup(c, feet[i]), RunOptions{}).record);
    });
  for (auto& x : th) x.join();
  for (int i = 0; i < 4; ++i) CHECK(par[i] == seq[i]);
}

TEST_CASE("sim: a diverging run ends as sim_error with a message", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat_clay();
  SimSetup c = config(5);
  c.hopper.leg_spring = 1e6;  // absurd stiffness on a near-massless leg, huge thrust
  c.hopper.leg_mass = 0.01;
  c.hopper.leg_inertia = 0.001;
  c.controller.hop_height_m = 2.0;
  c.hopper.max_thrust = 1e6;
  RunResult r = simulate_run(t, sim_setup(c, Foot::C), RunOptions{});
  CHECK(r.record.end.outcome == Outcome::sim_error);
  CHECK(r.record.end.cause == FallCause::sim_error);
  CHECK_FALSE(r.record.end.message.empty());
  CHECK(r.record.end.sim_time_s < 5.0);
}

TEST_CASE("sim: trace CSV of a run", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat_clay(30);
  RunOptions o;
  o.trace_period_s = 0.01;
  SimSetup c = config(3);
  c.sim.flight_dt = 0.005;  // flight steps that end on the 10 ms grid (8 ms steps end between its points)
  RunResult r = simulate_run(t, sim_setup(c, Foot::B), o);
  REQUIRE(r.trace.size() == 301);
  CHECK(r.trace[0].t == 0.0);
  CHECK(r.trace[1].t == Approx(0.01).margin(1e-9));
  std::ostringstream csv;
  write_trace_csv(csv, r.trace);
  std::string s = csv.str();
  CHECK(s.rfind("t,body_x,body_y,body_angle,", 0) == 0);
  CHECK(std::count(s.begin(), s.end(), '\n') == static_cast<long>(r.trace.size()) + 1);
}

TEST_CASE("sim: falls are detected (tilt with the balance loop off)", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat_clay();
  SimSetup c = config(20);
  c.controller.stance_kp = 0;
  c.controller.stance_kd = 0;
  RunResult r = simulate_run(t, sim_setup(c, Foot::C), RunOptions{});
  CHECK(r.record.end.outcome == Outcome::fell);
  CHECK(r.record.end.fall_time_s > 0);
  CHECK(r.record.end.fall_time_s < 20);
}

TEST_CASE("sim: adaptive K rises on clay and backs off when the foot slips", "[sim]") {
  ode_init_process();
  ode_init_thread();
  SimSetup c = config(20);
  c.controller.friction_adaptive = true;
  c.controller.adaptive_initial = 0.6;
  c.controller.adaptive_rate = 0.05;
  c.controller.adaptive_ceiling = 1.2;
  RunOptions o;
  o.trace_period_s = 0.01;
  // foot A barely slips on clay: K climbs (about rate × stance time)
  RunResult clay = simulate_run(flat_clay(), sim_setup(c, Foot::A), o);
  REQUIRE(clay.trace.size() > 100);
  CHECK(clay.record.end.outcome == Outcome::completed);
  CHECK(clay.trace.front().k_used == Approx(0.6));
  CHECK(clay.trace.back().k_used > 0.7);
  for (const TraceSample& s : clay.trace) CHECK(s.k_used <= 1.2 + 1e-12);
  // on ice the estimate is too high at first: the first slips cut it by the back-off factor
  Terrain ice = flat_clay();
  ice.segments[0].material.mu_s = 0.25;
  ice.segments[0].material.mu_k = 0.12;
  c.controller.adaptive_initial = 0.8;
  RunResult r = simulate_run(ice, sim_setup(c, Foot::C), o);
  bool backed_off = false;
  for (std::size_t i = 1; i < r.trace.size(); ++i)
    if (r.trace[i].k_used < r.trace[i - 1].k_used * 0.9) backed_off = true;
  CHECK(backed_off);
}

TEST_CASE("sim: an ODE error becomes sim_error and not an abort", "[sim]") {
  ode_init_process();
  ode_init_thread();
  SimSetup c = config(2);
  c.hopper.leg_inertia = 0;  // outside the key range: ODE's mass check fails in dBodySetMass
  RunResult r = simulate_run(flat_clay(), sim_setup(c, Foot::A), RunOptions{});
  CHECK(r.record.end.outcome == Outcome::sim_error);
  CHECK(r.record.end.message.find("ODE") != std::string::npos);
  // the process goes on: a normal run still works
  RunResult ok = simulate_run(flat_clay(), sim_setup(config(2), Foot::A), RunOptions{});
  CHECK(ok.record.end.outcome == Outcome::completed);
}

TEST_CASE("sim: the sized leg regulates the hop on flat clay, off its end of travel, at a few body weights",
          "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat_clay(60);
  RunOptions o;
  o.trace_period_s = 0.001;  // every physics step
  SimSetup c = config(20);
  // the height of the ankle above the ground in stance: the apex clearance is hip - L0 - this
  const double foot_height[3] = {c.feet.A.height, 2 * c.feet.B.heel_radius, 2 * c.feet.C.heel_radius};
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    INFO("foot " << foot_letter(foot));
    RunResult r = simulate_run(t, sim_setup(c, foot), o);
    REQUIRE(r.record.end.outcome == Outcome::completed);
    StanceFigures f = stance_figures(r, 0.1);
    REQUIRE(f.stances > 20);
    // the end of the travel (the bumper) in at most 5 % of stances; peak ground force <= 6 body weights
    CHECK(f.at_end_of_travel <= 0.05 * f.stances);
    CHECK(f.peak_fn <= 6.0 * r.record.weight_n);
    // contact penetration of every foot part under 10 % of foot C's heel radius (4 mm)
    double depth = 0;
    for (const ServoSample& smp : r.record.samples) depth = std::max(depth, static_cast<double>(smp.penetration));
    CHECK(depth < 0.1 * c.feet.C.heel_radius);
    // apex within 5 % of the commanded hop height after the third hop
    for (std::size_t k = 3; k < f.apex_hip.size(); ++k) {
      double clearance = f.apex_hip[k] - c.hopper.leg_rest_length - foot_height[static_cast<int>(foot)];
      CHECK(clearance == Approx(c.controller.hop_height_m).epsilon(0.05));
    }
    // hop period 0.5-1.1 s; mean speed within 10 % of the desired speed
    double period = (f.touchdowns.back() - f.touchdowns[3]) / static_cast<double>(f.touchdowns.size() - 4);
    CHECK(period > 0.5);
    CHECK(period < 1.1);
    CHECK(mean_speed(r.record, 3) == Approx(c.controller.desired_speed).epsilon(0.10));
  }
}

TEST_CASE("sim: the sensed leg force follows the real force through a hard landing", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat_clay(30);
  RunOptions o;
  o.trace_period_s = 0.001;
  SimSetup c = config(1.5);
  c.hopper.start_height = 1.2;  // lands at 4.9 m/s: onto the bumper
  c.controller.desired_speed = 0;
  RunResult r = simulate_run(t, sim_setup(c, Foot::B), o);
  double peak_fn = 0, peak_err = 0, peak_fh = 0, touchdown = -1, t_err = 0;
  bool end_of_travel = false;
  for (std::size_t i = 1; i < r.trace.size(); ++i) {
    const TraceSample& s = r.trace[i];
    const ServoSample& smp = r.record.samples[i - 1];
    if (s.fn <= c.controller.touchdown_load) {
      if (touchdown >= 0 && s.t - touchdown > 0.05) break;  // the first stance only
      continue;
    }
    if (touchdown < 0) touchdown = s.t;
    end_of_travel = end_of_travel || (smp.flags & kLegEndOfTravel);
    // the load along the leg: the ground force projected on the leg axis
    double psi = s.pose[1][2], ux = -std::sin(psi), uy = std::cos(psi);
    double along = s.fn * uy + s.ft * ux;  // flat ground: normal = +y, tangent = +x
    peak_fn = std::max(peak_fn, s.fn);
    peak_fh = std::max(peak_fh, s.leg_force);
    // the sensor (one step late) against the ground force: the light lower leg and foot between
    // them, whose own impact the leg does not carry (B's probe touches first: the heel lands ~16 ms
    // after the first contact, so the first 30 ms are left out)
    if (s.t - touchdown > 0.03 && std::fabs(s.leg_force - along) > peak_err) {
      peak_err = std::fabs(s.leg_force - along);
      t_err = s.t;
    }
  }
  INFO("peak ground force " << peak_fn << " N, peak sensed " << peak_fh << " N, largest gap " << peak_err << " N at " << t_err << " s (touchdown " << touchdown << " s)");
  CHECK(end_of_travel);             // the landing reached the bumper
  CHECK(peak_fh > 0.8 * peak_fn);   // the sensor saw the peak
  CHECK(peak_err < 0.15 * peak_fn); // and followed it
}

TEST_CASE("sim: passive flight conserves energy to integration error", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat_clay(30);
  SimSetup c = config(2);
  c.hopper.start_height = 20;  // far above the ground: one second of flight, no contact
  SimRun run(t, sim_setup(c, Foot::C), RunOptions{});
  // a swing of the leg, then nothing: only the passive springs act
  auto energy = [&run] {
    dBodyID b[kMaxHopperBodies];
    double e = 0;
    for (int i = 0, n = hopper_bodies(run.w.model, b); i < n; ++i) {
      dMass m;
      dBodyGetMass(b[i], &m);
      const dReal* v = dBodyGetLinearVel(b[i]);
      const dReal* a = dBodyGetAngularVel(b[i]);
      e += 0.5 * m.mass * (v[0] * v[0] + v[1] * v[1]) + 0.5 * m.I[10] * a[2] * a[2] +
           m.mass * 9.81 * dBodyGetPosition(b[i])[1];
    }
    return e;
  };
  for (int i = 0; i < 100; ++i) {
    actuate(run.model, run.w, run.state, 5.0, 0.0);
    run.w.physics_step();
  }
  double e0 = energy();
  for (int i = 0; i < 900; ++i) {
    actuate(run.model, run.w, run.state, 0.0, 0.0);
    run.w.physics_step();
  }
  REQUIRE(run.w.n_contacts == 0);
  // no energy gain beyond integration error (the joint dampers may only take energy out)
  CHECK(energy() - e0 < 1e-3 * std::fabs(e0));
}

namespace {

// flat clay to x = 2 m, then a straight descent of `deg` degrees for `length` m, then flat again
Terrain descent(double deg, double length) {
  Terrain t = flat_clay(2);
  Segment s = t.segments.back();
  s.x0 = 2;
  s.y0 = 0;
  s.x1 = 2 + length * std::cos(deg * M_PI / 180);
  s.y1 = -length * std::sin(deg * M_PI / 180);
  t.segments.push_back(s);
  Segment f = s;
  f.x0 = s.x1;
  f.y0 = f.y1 = s.y1;
  f.x1 = s.x1 + 100;
  t.segments.push_back(f);
  return t;
}

}  // namespace

// the hip's vertical speed at each touchdown (first loaded sample after min_flight_s unloaded),
// with the hip's x there
struct Touchdown {
  double x, vy;
};
std::vector<Touchdown> touchdown_speeds(const RunResult& r, double min_flight_s) {
  std::vector<Touchdown> v;
  double last_loaded = -1e9;
  for (std::size_t i = 2; i < r.trace.size(); ++i) {
    const TraceSample& s = r.trace[i];
    if (!(r.record.samples[i - 1].flags & kFootContact)) continue;
    if (s.t - last_loaded >= min_flight_s) {
      const TraceSample& b = r.trace[i - 2];
      v.push_back({s.hip[0], (s.hip[1] - b.hip[1]) / (s.t - b.t)});
    }
    last_loaded = s.t;
  }
  return v;
}

// mean touchdown vertical speed of the touchdowns with x in [x0, x1]
double mean_vy(const std::vector<Touchdown>& v, double x0, double x1) {
  double sum = 0;
  int n = 0;
  for (const Touchdown& d : v)
    if (d.x >= x0 && d.x <= x1) {
      sum += d.vy;
      ++n;
    }
  return n ? sum / n : 0;
}

TEST_CASE("sim: down a 20 deg slope the slope-compensated hop lands at a few body weights", "[sim]") {
  ode_init_process();
  ode_init_thread();
  // 16 m of 20 deg descent from x = 2 m: about 20 hops on the slope at the desired 0.8 m/s
  Terrain t = descent(20, 16);
  const double slope_end = t.segments[1].x1;
  RunOptions o;
  o.trace_period_s = 0.001;
  SimSetup c = config(22);
  for (Foot foot : {Foot::A, Foot::B, Foot::C}) {
    INFO("foot " << foot_letter(foot));
    RunResult on = simulate_run(t, sim_setup(c, foot), o);
    REQUIRE(on.record.end.outcome == Outcome::completed);
    StanceFigures f = stance_figures(on, 0.1);
    REQUIRE(f.stances > 20);
    CHECK(f.peak_fn <= 6.0 * on.record.weight_n);
    CHECK(f.at_end_of_travel <= 0.05 * f.stances);
    // (the first touchdown, from the start height, is not a hop)
    // the hip meets the ground at about the flat hop's vertical speed on the slope too: within
    // 30 % (B's probe and C's sole sense the 20 deg as about 13 deg, and the descent adds speed)
    std::vector<Touchdown> td = touchdown_speeds(on, 0.1);
    const double flat_vy = mean_vy(td, 0.3, 2), slope_vy = mean_vy(td, 4, slope_end - 1);
    REQUIRE(flat_vy < -2);
    CHECK(slope_vy / flat_vy < 1.3);
    // without the compensation every hop on the slope lands faster (or the run falls: B does)
    SimSetup off = c;
    off.controller.hop_slope_gain = 0;
    RunResult r0 = simulate_run(t, sim_setup(off, foot), o);
    const double slope_vy0 = mean_vy(touchdown_speeds(r0, 0.1), 4, slope_end - 1);
    INFO("without: " << to_string(r0.record.end.outcome) << ", landing " << slope_vy0 << " m/s");
    CHECK((r0.record.end.outcome == Outcome::fell || slope_vy0 / flat_vy > 1.3));
    CHECK(slope_vy0 < slope_vy);
  }
}

TEST_CASE("sim: foot C's sole touches only at crests (feet.C.sole off: no sole; the same run on the flat)", "[sim]") {
  ode_init_process();
  ode_init_thread();
  SimSetup on = config(10), off = config(10);
  off.feet.C.sole = false;
  const Terrain flat30 = flat_clay(30);
  auto parts = [&flat30](const SimSetup& c) {
    SimRun run(flat30, sim_setup(c, Foot::C), RunOptions{});
    int soles = 0;
    for (int i = 0; i < run.w.model.n_geoms; ++i) soles += run.w.model.geoms[i].kind == PartKind::sole;
    return std::make_pair(run.w.model.n_geoms, soles);
  };
  CHECK(parts(on).second == 1);
  CHECK(parts(off).second == 0);
  CHECK(parts(off).first == parts(on).first - 1);
  // recessed by half a heel radius, the sole never reaches flat ground: the runs are the same
  RunResult a = simulate_run(flat_clay(), sim_setup(on, Foot::C), RunOptions{});
  RunResult b = simulate_run(flat_clay(), sim_setup(off, Foot::C), RunOptions{});
  REQUIRE(a.record.samples.size() == b.record.samples.size());
  CHECK(a.record.samples.back().hip_x == b.record.samples.back().hip_x);
  // over a crest (a 20 deg ascent to a roof, then down) it touches, and the run changes
  Terrain roof;
  roof.terrain_class = "hills";
  const double xs[5] = {-5, 3, 5, 7, 40}, ys[5] = {0, 0, 2 * std::tan(20 * M_PI / 180), 0, 0};
  for (int i = 0; i < 4; ++i) {
    Segment s;
    s.x0 = xs[i];
    s.y0 = ys[i];
    s.x1 = xs[i + 1];
    s.y1 = ys[i + 1];
    s.material.mu_s = 0.9;
    s.material.mu_k = 0.7;
    roof.segments.push_back(s);
  }
  roof.start_x = 0;
  RunResult c = simulate_run(roof, sim_setup(on, Foot::C), RunOptions{});
  RunResult d = simulate_run(roof, sim_setup(off, Foot::C), RunOptions{});
  CHECK(c.record.samples.back().hip_x != d.record.samples.back().hip_x);
}

TEST_CASE("sim: foot B's probe tip slides at min(ground mu and feet.B.probe_mu) and the heel grips", "[sim]") {
  ode_init_process();
  ode_init_thread();
  const Terrain flat30 = flat_clay(30);
  const Material& clay = flat30.segments[0].material;
  // the friction coefficient each of B's parts gets on clay while sticking
  auto mus = [&](const SimSetup& c) {
    SimRun run(flat30, sim_setup(c, Foot::B), RunOptions{});
    double probe = -1, heel = -1;
    for (int i = 0; i < run.w.model.n_geoms; ++i) {
      const HopperGeom& g = run.w.model.geoms[i];
      double mu = contact_mu(clay, g.material, FrictionState{});
      if (g.kind == PartKind::probe) probe = mu;
      if (g.kind == PartKind::heel) heel = mu;
    }
    return std::make_pair(probe, heel);
  };
  SimSetup slippery = config(10), grippy = config(10);
  grippy.feet.B.probe_mu = 5;
  CHECK(mus(slippery).first == Approx(0.2));
  CHECK(mus(slippery).second == Approx(0.9));
  CHECK(mus(grippy).first == Approx(0.9));
  // the tip touches the flat in every stance, so its friction changes the run
  RunResult a = simulate_run(flat_clay(), sim_setup(slippery, Foot::B), RunOptions{});
  RunResult b = simulate_run(flat_clay(), sim_setup(grippy, Foot::B), RunOptions{});
  CHECK(a.record.end.outcome == Outcome::completed);
  CHECK(a.record.samples.back().hip_x != b.record.samples.back().hip_x);
}

TEST_CASE("sim: the ground-angle oracle gives the controller the terrain's slope under the foot", "[sim]") {
  ode_init_process();
  ode_init_thread();
  // foot B down a 20 deg slope: its probe's estimate differs from the slope by degrees in stance
  Terrain t = descent(20, 8);
  RunOptions o;
  o.trace_period_s = 0.001;
  SimSetup c = config(8);
  c.sim.flight_dt = c.sim.dt;  // a trace row at every physics step
  // the largest |estimate - slope under the foot| over the trace rows in contact, away from vertices
  auto worst_error = [&](const RunResult& r) {
    double worst = 0;
    int rows = 0;
    for (const TraceSample& s : r.trace) {
      if (s.fn <= 0) continue;
      bool near_vertex = false;
      // (the contact point lies within the foot's reach of the ankle)
      for (const Segment& g : t.segments) near_vertex |= std::abs(s.ankle[0] - g.x0) < 0.3;
      if (near_vertex) continue;
      worst = std::max(worst, std::abs(s.ground_angle_est - s.ground_angle_true));
      ++rows;
    }
    INFO("rows in contact " << rows);
    CHECK(rows > 1000);
    return worst;
  };
  RunResult sensed = simulate_run(t, sim_setup(c, Foot::B), o);
  CHECK(worst_error(sensed) > 0.05);
  c.controller.ground_angle_oracle = true;
  RunResult oracle = simulate_run(t, sim_setup(c, Foot::B), o);
  CHECK(worst_error(oracle) < 1e-6);
}

TEST_CASE("sim: a run stepped stage by stage is the run simulate_run gives", "[sim]") {
  ode_init_process();
  ode_init_thread();
  const Terrain t = flat_clay();
  const SimSetup su = sim_setup(config(3), Foot::B);
  const RunResult whole = simulate_run(t, su, RunOptions{});
  SimRun run(t, su, RunOptions{});
  const RunModel& m = run.model;
  long flights = 0, servo_steps = 0;
  for (;;) {
    const long n = flight_steps(m, run.w, run.state);
    if (n > 1) {
      flight_step(m, run.w, run.state, n);
      ++flights;
    } else {
      control(m, run.state, 1);
      actuate(m, run.w, run.state, run.state.act.tb, run.state.act.thrust);
      step(m, run.w, run.state, 1);
      ++servo_steps;
    }
    sense(m, run.w, run.state);
    record(m, run.w, run.state);
    if (end_of_run(m, run.w, run.state)) break;
  }
  CHECK(flights > 0);
  CHECK(servo_steps > 0);
  CHECK(run.state.result.record.samples.size() == whole.record.samples.size());
  CHECK(record_hash(run.state.result.record) == record_hash(whole.record));
  CHECK_FALSE(harness_step(m, run.w, run.state));  // an ended run takes no further step
}
