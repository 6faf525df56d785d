// run.cpp: a run's set-up (its model and start state) and the stages that move it — control,
// actuate, step — and the harness step that strings the stages together.
#include "sim/run.h"

#include <algorithm>
#include <cmath>

#include "model/feet.h"

namespace hop {

namespace {

// start in flight over the run-up, moving at the desired speed, the leg at its neutral angle
void place_hopper(const Terrain& terrain, const SimSetup& su, SimWorld& w) {
  const ControllerParams& cp = su.controller;
  const HopperParams& hp = su.hopper;
  const StartJitter& j = su.jitter;
  HopperPose pose;
  pose.hip_x = terrain.start_x + j.x_m;
  pose.vx = cp.desired_speed + j.vx_m_s;
  SensorReadings s0;
  s0.body_vx = cp.desired_speed;
  s0.leg_length = hp.leg_rest_length;
  pose.leg_angle = flight_leg_angle(cp, s0) + j.leg_rad;
  pose.body_pitch = j.pitch_rad;
  double g0 = ground_height_at(terrain, pose.hip_x);
  pose.hip_y = g0 + hp.leg_rest_length + 0.5;
  build_hopper(w.world, hp, su.feet, su.solver, su.sim.dt, su.foot, pose, &w.model);
  dJointSetFeedback(w.model.slider, &w.leg_feedback);  // the leg's load cell reads the stops too
  double low = lowest_foot_point(w.model);
  translate_hopper(w.model, 0, g0 + std::max(0.005, hp.start_height + j.height_m) - low);
}

}  // namespace

RunModel build_run_model(const Terrain& terrain, const SimSetup& su, const RunOptions& opt, SimWorld& w) {
  RunModel m;
  m.setup = su;
  m.terrain = &terrain;
  m.trace_period = opt.trace_period_s;
  place_hopper(terrain, su, w);
  const HopperParams& hp = su.hopper;
  MachineModel mm;
  mm.max_hip_torque = hp.max_hip_torque;
  mm.max_thrust = hp.max_thrust;
  mm.mass = hopper_mass(w.model);
  mm.unsprung_mass = unsprung_mass(w.model);
  mm.leg_spring = hp.leg_spring;
  mm.leg_damping = hp.leg_damping;
  mm.leg_rest_length = hp.leg_rest_length;
  mm.gravity = su.sim.gravity;
  mm.foot = foot_levers(w.model, su.feet);
  m.loop = make_control_loop(su.controller, mm, su.sim.dt);
  m.weight_n = mm.mass * mm.gravity;
  m.energy_limit = su.sim.max_energy_ratio * m.weight_n * hp.leg_rest_length;
  m.end_of_travel_x = -(hp.leg_bumper_travel > 0 ? hp.leg_travel - hp.leg_bumper_travel : hp.leg_travel - 1e-3);
  m.n_bodies = hopper_bodies(w.model, m.bodies);
  for (int i = 0; i < m.n_bodies; ++i) {
    dMass dm;
    dBodyGetMass(m.bodies[i], &dm);
    m.body_mass[i] = dm.mass;
    m.body_izz[i] = dm.I[10];
  }
  return m;
}

RunState start_state(const RunModel& m, SimWorld& w) {
  const SimSetup& su = m.setup;
  RunState s;
  RunRecord& rec = s.result.record;
  rec.terrain = m.terrain->index;
  rec.terrain_class = m.terrain->terrain_class;
  rec.foot = su.foot;
  rec.variant = su.variant;
  rec.dt = su.sim.dt;
  rec.samples.reserve(static_cast<std::size_t>(std::ceil(su.duration_s / su.sim.dt)) + 2);
  if (m.trace_period > 0) s.result.trace.reserve(static_cast<std::size_t>(su.duration_s / m.trace_period) + 2);
  s.ctl = control_start(m.loop);
  s.act = idle_actuation(m.loop, s.ctl);
  rec.weight_n = m.weight_n;
  sense(m, w, s);
  rec.start_x = s.hip_x;
  if (m.trace_period > 0) {
    // the start pose is the first trace row
    ServoSample smp;
    smp.foot_x = static_cast<float>(s.hip_x);
    record_trace(m, w, s, smp);
  }
  return s;
}

void control(const RunModel& m, RunState& s, long periods) {
  const ControlTick tick = controller_tick(m.loop, s.ctl, s.sensors, periods);
  s.ctl = tick.state;
  s.act = tick.out;
}

void actuate(const RunModel& m, SimWorld& w, RunState& s, double tb, double thrust) {
  const HopperModel& hm = w.model;
  const HopperParams& hp = m.setup.hopper;
  dBodyAddTorque(hm.upper, 0, 0, tb);
  dBodyAddTorque(hm.body, 0, 0, -tb);
  // leg spring and bumper (model physics) plus the hop actuator
  const SimWorld::JointReadings& j = w.joints();
  const double x = j.leg_x, v = j.leg_rate;
  s.leg_axial_applied = leg_passive_force(hp, x, v) - hp.leg_damping * v + thrust;
  dJointAddPistonForce(hm.slider, s.leg_axial_applied);
  apply_foot_springs(hm, j.foot_deflection);
}

void step(const RunModel& m, SimWorld& w, RunState& s, long periods) {
  const double dt = m.setup.sim.dt;
  s.step_periods = periods;
  s.substeps = 1;
  if (periods > 1) {
    w.physics_step(dt * static_cast<double>(periods), true);
    return;
  }
  const int k = touchdown_substeps(m, w, s);
  s.substeps = k;
  for (int i = 0; i < k; ++i) {
    // ODE clears the forces after each step: the commands are held, the springs follow the motion
    if (i > 0) actuate(m, w, s, s.act.tb, s.act.thrust);
    w.physics_step(dt / k);
    if (i + 1 < k) sense_substep(w, s);
  }
}

void advance(const RunModel& m, SimWorld& w, RunState& s, long periods) {
  control(m, s, periods);
  actuate(m, w, s, s.act.tb, s.act.thrust);
  step(m, w, s, periods);
}

// A landing is resolved in substeps: the first sim.touchdown_window_s of each contact (foot A's
// block turns flat on the ground in about 10 ms, from a corner's impact to the sole's), and a step in
// which a part can come to touch (its clearance within the step is gone). With sim.slide_substeps,
// so is a step after one in which loaded parts slid, or held with friction near their bound: the
// stick/slip switch (model/contact.h) is decided on the last step's forces, so a 1 ms step starts
// and ends slips late, and on steep or slippery ground that is what the step changes. A step in which
// a joint would pass one of its stops by more than kStopSlackM is an impact too: touchdown substeps.
int touchdown_substeps(const RunModel& m, const SimWorld& w, const RunState& s) {
  const SimParams& sp = m.setup.sim;
  int k = 1;
  if (sp.touchdown_substeps > 1) {
    const bool landing = w.n_contacts > 0 ? w.t - s.contact_since < sp.touchdown_window_s - 1e-9
                                          : w.clearance(sp.dt) <= 0;
    // a joint reaching a stop within the period (the leg's full extension at liftoff): ODE holds a
    // stop only from the step after the joint passed it, so a step's overshoot is the joint's rate
    // times the step (2.5 m/s at liftoff: 1.25 mm in the default 2 substeps)
    if (landing || stop_overshoot(m, w, sp.dt) > kStopSlackM) k = sp.touchdown_substeps;
  }
  if (sp.slide_substeps > k && w.slip_risk_load(sp.slide_near_limit) > sp.slide_load) k = sp.slide_substeps;
  return k;
}

bool harness_step(const RunModel& m, SimWorld& w, RunState& s) {
  if (s.ended) return false;
  s.n_taken_back = 0;
  const long n = flight_steps(m, w, s);
  if (n > 1) flight_step(m, w, s, n);
  else advance(m, w, s, 1);
  sense(m, w, s);
  record(m, w, s);
  return !end_of_run(m, w, s);
}

SimRun::SimRun(const Terrain& terrain, const SimSetup& setup, const RunOptions& opt)
    : w(terrain, setup.sim, setup.solver), model(build_run_model(terrain, setup, opt, w)), state(start_state(model, w)) {}

void SimRun::run() {
  while (harness_step()) {
  }
}

}  // namespace hop
