// run.cpp: a full run — start pose, the harness step (control loop, physics, sensors, recording).
#include <algorithm>
#include <cmath>

#include "model/feet.h"
#include "sim/sim_world.h"

namespace hop {

SimRun::SimRun(const Terrain& terrain, const SimSetup& su, const RunOptions& opt)
    : setup(su), w(terrain, su.sim, su.solver) {
  RunRecord& rec = result.record;
  rec.terrain = terrain.index;
  rec.terrain_class = terrain.terrain_class;
  rec.foot = setup.foot;
  rec.variant = setup.variant;
  rec.dt = setup.sim.dt;
  rec.samples.reserve(static_cast<std::size_t>(std::ceil(setup.duration_s / setup.sim.dt)) + 2);
  trace_period_ = opt.trace_period_s;
  if (trace_period_ > 0) result.trace.reserve(static_cast<std::size_t>(setup.duration_s / trace_period_) + 2);
  place_hopper(terrain);
  const HopperParams& hp = setup.hopper;
  MachineModel mm;
  mm.max_hip_torque = hp.max_hip_torque;
  mm.max_thrust = hp.max_thrust;
  mm.mass = hopper_mass(w.model);
  mm.unsprung_mass = unsprung_mass(w.model);
  mm.leg_spring = hp.leg_spring;
  mm.leg_rest_length = hp.leg_rest_length;
  mm.gravity = setup.sim.gravity;
  loop_ = make_control_loop(setup.controller, mm, setup.sim.dt);
  ctl_ = control_start(loop_);
  act_ = idle_actuation(loop_, ctl_);
  rec.weight_n = mm.mass * mm.gravity;
  energy_limit_ = setup.sim.max_energy_ratio * rec.weight_n * hp.leg_rest_length;
  end_of_travel_x_ = -(hp.leg_bumper_travel > 0 ? hp.leg_travel - hp.leg_bumper_travel : hp.leg_travel - 1e-3);
  n_bodies_ = hopper_bodies(w.model, bodies_);
  for (int i = 0; i < n_bodies_; ++i) {
    dMass m;
    dBodyGetMass(bodies_[i], &m);
    body_mass_[i] = m.mass;
    body_izz_[i] = m.I[10];
  }
  hip_point(w.model, &hip_x_, &hip_y_);
  rec.start_x = hip_x_;
  read_sensors();
  if (trace_period_ > 0) {
    // the start pose is the first trace row
    ServoSample smp;
    smp.foot_x = static_cast<float>(hip_x_);
    record_trace(smp);
  }
}

void SimRun::place_hopper(const Terrain& terrain) {
  // start in flight over the run-up, moving at the desired speed, the leg at its neutral angle
  const ControllerParams& cp = setup.controller;
  const HopperParams& hp = setup.hopper;
  const StartJitter& j = setup.jitter;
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
  build_hopper(w.world, hp, setup.feet, setup.solver, setup.sim.dt, setup.foot, pose, &w.model);
  dJointSetFeedback(w.model.slider, &w.leg_feedback);  // the leg's load cell reads the stops too
  double low = lowest_foot_point(w.model);
  translate_hopper(w.model, 0, g0 + std::max(0.005, hp.start_height + j.height_m) - low);
}

bool SimRun::harness_step() {
  if (ended_) return false;
  const long n = flight_steps();
  if (n > 1) {
    // a flight step, kept only if every part is still clear of everything after it
    const BodyStates before = save_bodies();
    const ControlState ctl_before = ctl_;
    step_with(n);
    if (w.clearance(0.0) <= setup.sim.flight_margin_m) {
      restore_bodies(before);
      ctl_ = ctl_before;
      step_with(1);
    }
  } else {
    step_with(1);
  }
  read_contacts();
  if (w.n_contacts == 0) contact_since_ = -1;
  else if (contact_since_ < 0) contact_since_ = w.t;
  read_sensors();
  hip_point(w.model, &hip_x_, &hip_y_);
  record_sample();
  return !check_end();
}

// the control loop and one physics step of n servo periods
void SimRun::step_with(long n) {
  ControlTick tick = controller_tick(loop_, ctl_, s_, n);
  ctl_ = tick.state;
  act_ = tick.out;
  apply_actuators(act_.tb, act_.thrust);
  step_periods_ = n;
  substeps_ = 1;
  if (n > 1) {
    w.physics_step(setup.sim.dt * static_cast<double>(n), true);
    return;
  }
  const int k = touchdown_substeps();
  substeps_ = k;
  for (int i = 0; i < k; ++i) {
    // ODE clears the forces after each step: the commands are held, the springs follow the motion
    if (i > 0) apply_actuators(act_.tb, act_.thrust);
    w.physics_step(setup.sim.dt / k);
    if (i + 1 < k) add_substep();
  }
}

// A landing is resolved in substeps: the first sim.touchdown_window_s of each contact (foot A's
// block turns flat on the ground in about 10 ms, from a corner's impact to the sole's), and a step in
// which a part can come to touch (its clearance within the step is gone). With sim.slide_substeps,
// so is a step after one in which loaded parts slid, or held with friction near their bound: the
// stick/slip switch (model/contact.h) is decided on the last step's forces, so a 1 ms step starts
// and ends slips late, and on steep or slippery ground that is what the step changes.
int SimRun::touchdown_substeps() const {
  const SimParams& sp = setup.sim;
  int k = 1;
  if (sp.touchdown_substeps > 1) {
    const bool landing = w.n_contacts > 0 ? w.t - contact_since_ < sp.touchdown_window_s - 1e-9
                                          : w.clearance(sp.dt) <= 0;
    if (landing) k = sp.touchdown_substeps;
  }
  if (sp.slide_substeps > k && w.slip_risk_load(sp.slide_near_limit) > sp.slide_load) k = sp.slide_substeps;
  return k;
}

void SimRun::apply_actuators(double tb, double thrust) {
  const HopperModel& m = w.model;
  const HopperParams& hp = setup.hopper;
  dBodyAddTorque(m.upper, 0, 0, tb);
  dBodyAddTorque(m.body, 0, 0, -tb);
  // leg spring and bumper (model physics) plus the hop actuator
  const SimWorld::JointReadings& j = w.joints();
  const double x = j.leg_x, v = j.leg_rate;
  leg_axial_applied_ = leg_passive_force(hp, x, v) - hp.leg_damping * v + thrust;
  dJointAddPistonForce(m.slider, leg_axial_applied_);
  apply_foot_springs(m, j.foot_deflection);
}

void SimRun::run() {
  while (harness_step()) {
  }
}

// --- recording -------------------------------------------------------------------------------------

void SimRun::record_sample() {
  const HopperModel& m = w.model;
  ServoSample smp;
  smp.t = w.t;
  const double hx = hip_x_;
  smp.hip_x = static_cast<float>(hx);
  smp.hip_y = static_cast<float>(hip_y_);
  smp.body_pitch = static_cast<float>(s_.body_pitch);
  smp.leg_angle = static_cast<float>(s_.leg_angle);
  double nx = 0, ny = 1;
  std::uint8_t flags = 0;
  if (contact_.main >= 0) {
    const ContactRec& r = w.recs[contact_.main];
    smp.foot_x = static_cast<float>(r.px);
    smp.foot_y = static_cast<float>(r.py);
    nx = r.nx;
    ny = r.ny;
    smp.segment = r.segment;
    if (r.obstacle >= 0) flags |= kObstacle;
    smp.slip_speed = static_cast<float>(s_.foot_slip_speed);
  } else {
    double ax, ay;
    ankle_point(m, &ax, &ay);
    smp.foot_x = static_cast<float>(ax);
    smp.foot_y = static_cast<float>(ay);
    smp.segment = segment_index_at(*w.terrain, hx);
  }
  double fn = contact_.fx * nx + contact_.fy * ny;
  smp.fn = static_cast<float>(std::max(fn, 0.0));
  smp.ft = static_cast<float>(contact_.fx * ny - contact_.fy * nx);
  smp.tb_cmd = static_cast<float>(ctl_.held.tb);
  smp.tb_applied = static_cast<float>(act_.tb);
  smp.fh = static_cast<float>(s_.leg_force);
  smp.ground_angle_est = static_cast<float>(s_.ground_angle);
  smp.penetration = static_cast<float>(contact_.max_depth);
  if (fn > setup.controller.touchdown_load) flags |= kFootContact;
  if (act_.clipped) flags |= kTbClipped;
  if (contact_.arm_fn > 0) flags |= kArmTouch;
  if (ctl_.held.law == ControlLaw::stance) flags |= kStanceLaw;
  if (w.joints().leg_x <= end_of_travel_x_) flags |= kLegEndOfTravel;
  smp.flags = flags;
  smp.steps = static_cast<std::uint16_t>(step_periods_);
  result.record.samples.push_back(smp);

  // trace at its own period
  if (trace_period_ > 0 && w.t + 1e-9 >= next_trace_) record_trace(smp);
}

void SimRun::record_trace(const ServoSample& smp) {
  const HopperModel& m = w.model;
  // the next row at the next point of the period's grid not yet passed (a flight step longer than
  // the period passes several: its row stands for them)
  do next_trace_ += trace_period_;
  while (next_trace_ <= w.t + 1e-9 && trace_period_ >= setup.sim.dt);
  TraceSample tr;
  tr.t = w.t;
  dBodyID bodies[4] = {m.body, m.upper, m.lower, m.foot_body};
  for (int b = 0; b < 4; ++b) {
    const dReal* p = dBodyGetPosition(bodies[b]);
    tr.pose[b][0] = p[0];
    tr.pose[b][1] = p[1];
    tr.pose[b][2] = body_angle(bodies[b]);
  }
  hip_point(m, &tr.hip[0], &tr.hip[1]);
  ankle_point(m, &tr.ankle[0], &tr.ankle[1]);
  double half = 0.5 * setup.hopper.arm_length, c = std::cos(s_.body_pitch), s = std::sin(s_.body_pitch);
  tr.arm[0][0] = tr.pose[0][0] - half * c;
  tr.arm[0][1] = tr.pose[0][1] - half * s;
  tr.arm[1][0] = tr.pose[0][0] + half * c;
  tr.arm[1][1] = tr.pose[0][1] + half * s;
  double xs[4], ys[4];
  tr.n_foot_pts = foot_outline(m, setup.feet, xs, ys);
  for (int k = 0; k < tr.n_foot_pts; ++k) {
    tr.foot_pts[k][0] = xs[k];
    tr.foot_pts[k][1] = ys[k];
  }
  tr.fn = smp.fn;
  tr.ft = smp.ft;
  tr.arm_fn = contact_.arm_fn;
  tr.tb_cmd = ctl_.held.tb;
  tr.tb_applied = act_.tb;
  tr.thrust_cmd = act_.thrust;
  tr.leg_force = s_.leg_force;
  tr.leg_length = s_.leg_length;
  tr.stance_law = ctl_.held.law == ControlLaw::stance ? 1 : 0;
  tr.ground_angle_est = s_.ground_angle;
  tr.ground_angle_true = ground_slope_at(*w.terrain, smp.foot_x);
  tr.k_used = act_.k_used;
  tr.clipped = act_.clipped ? 1 : 0;
  tr.penetration = contact_.max_depth;
  result.trace.push_back(tr);
}

}  // namespace hop
