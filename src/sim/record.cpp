// record.cpp: the record stage — one servo sample per harness step (what the evaluator reads) and
// the trace rows at their own period (what replay and the strobe pictures draw).
#include <algorithm>
#include <cmath>

#include "model/feet.h"
#include "sim/run.h"

namespace hop {

void record(const RunModel& rm, SimWorld& w, RunState& st) {
  const HopperModel& m = w.model;
  ServoSample smp;
  smp.t = w.t;
  const double hx = st.hip_x;
  smp.hip_x = static_cast<float>(hx);
  smp.hip_y = static_cast<float>(st.hip_y);
  smp.body_pitch = static_cast<float>(st.sensors.body_pitch);
  smp.leg_angle = static_cast<float>(st.sensors.leg_angle);
  double nx = 0, ny = 1;
  std::uint8_t flags = 0;
  if (st.contact.main >= 0) {
    const ContactRec& r = w.recs[st.contact.main];
    smp.foot_x = static_cast<float>(r.px);
    smp.foot_y = static_cast<float>(r.py);
    nx = r.nx;
    ny = r.ny;
    smp.segment = r.segment;
    if (r.obstacle >= 0) flags |= kObstacle;
    smp.slip_speed = static_cast<float>(ground_slip_speed(w));
  } else {
    double ax, ay;
    ankle_point(m, &ax, &ay);
    smp.foot_x = static_cast<float>(ax);
    smp.foot_y = static_cast<float>(ay);
    smp.segment = segment_index_near(*w.terrain, hx, &st.hip_segment);
  }
  double fn = st.contact.fx * nx + st.contact.fy * ny;
  smp.fn = static_cast<float>(std::max(fn, 0.0));
  smp.ft = static_cast<float>(st.contact.fx * ny - st.contact.fy * nx);
  smp.tb_cmd = static_cast<float>(st.ctl.held.tb);
  smp.tb_applied = static_cast<float>(st.act.tb);
  smp.fh = static_cast<float>(st.sensors.leg_force);
  smp.ground_angle_est = static_cast<float>(st.sensors.ground_angle);
  smp.penetration = static_cast<float>(st.contact.max_depth);
  smp.k_used = static_cast<float>(st.act.k_used);
  if (fn > rm.setup.controller.touchdown_load) {
    flags |= kFootContact;
    // the cone at the ground: the leg's tilt from the true normal under the main contact
    const double tilt = st.sensors.leg_angle - std::atan2(-nx, ny);
    const MachineModel& mm = rm.loop.machine;
    const double foot =
        foot_moment_held(st.sensors.foot_moment, st.sensors.foot_axial, mm.foot.front, mm.foot.back);
    if (cone_infeasible(st.sensors.leg_length, st.sensors.foot_axial, tilt, st.act.k_used, mm.max_hip_torque, foot))
      flags |= kConeInfeasible;
  }
  if (st.act.clipped) flags |= kTbClipped;
  if (st.contact.arm_fn > 0) flags |= kArmTouch;
  if (st.ctl.held.law == ControlLaw::stance) flags |= kStanceLaw;
  if (w.joints().leg_x <= rm.end_of_travel_x) flags |= kLegEndOfTravel;
  smp.flags = flags;
  smp.steps = static_cast<std::uint16_t>(st.step_periods);
  st.result.record.samples.push_back(smp);

  // trace at its own period
  if (rm.trace_period > 0 && w.t + 1e-9 >= st.next_trace) record_trace(rm, w, st, smp);
}

void record_trace(const RunModel& rm, const SimWorld& w, RunState& st, const ServoSample& smp) {
  const HopperModel& m = w.model;
  // the next row at the next point of the period's grid not yet passed (a flight step longer than
  // the period passes several: its row stands for them)
  do st.next_trace += rm.trace_period;
  while (st.next_trace <= w.t + 1e-9 && rm.trace_period >= rm.setup.sim.dt);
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
  double half = 0.5 * rm.setup.hopper.arm_length, c = std::cos(st.sensors.body_pitch), s = std::sin(st.sensors.body_pitch);
  tr.arm[0][0] = tr.pose[0][0] - half * c;
  tr.arm[0][1] = tr.pose[0][1] - half * s;
  tr.arm[1][0] = tr.pose[0][0] + half * c;
  tr.arm[1][1] = tr.pose[0][1] + half * s;
  double xs[4], ys[4];
  tr.n_foot_pts = foot_outline(m, rm.setup.feet, xs, ys);
  for (int k = 0; k < tr.n_foot_pts; ++k) {
    tr.foot_pts[k][0] = xs[k];
    tr.foot_pts[k][1] = ys[k];
  }
  tr.fn = smp.fn;
  tr.ft = smp.ft;
  tr.arm_fn = st.contact.arm_fn;
  tr.tb_cmd = st.ctl.held.tb;
  tr.tb_applied = st.act.tb;
  tr.thrust_cmd = st.act.thrust;
  tr.leg_force = st.sensors.leg_force;
  tr.leg_length = st.sensors.leg_length;
  tr.stance_law = st.ctl.held.law == ControlLaw::stance ? 1 : 0;
  tr.ground_angle_est = st.sensors.ground_angle;
  tr.ground_angle_true = ground_slope_at(*w.terrain, smp.foot_x);
  tr.k_used = st.act.k_used;
  tr.clipped = st.act.clipped ? 1 : 0;
  tr.penetration = st.contact.max_depth;
  st.result.trace.push_back(tr);
}

}  // namespace hop
