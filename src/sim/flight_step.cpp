// flight_step.cpp: the longer physics step of free flight (sim.flight_dt).
//
// In flight nothing in the hopper is stiff to the integrator: the leg rests on its stop, the foot
// springs swing at 6–18 Hz (A's ankle at 115 rad/s is the fastest) and C's heel slider is implicit
// (tune_soft_joints keeps its spring the same at any step). What needs the short step is contact. So
// a run takes a step of sim.flight_dt (a whole number of sim.dt; near the ground, or before a tick, a
// shorter whole number) when
//   - no part of the hopper is touching anything, and no part can reach within sim.flight_margin_m
//     of the ground or an obstacle within the step at its present speed (SimWorld::clearance),
//   - the step passes over no controller tick (it is shortened to end at the tick), and does not pass
//     the end of the run,
//   - no joint would pass one of its stops by more than kStopSlackM within the step at its present
//     rate (stop_overshoot: ODE holds a stop only from the step after the joint passed it, so a
//     leg snapping to full extension at 2.5 m/s went 20 mm past in an 8 ms step, and its stop then
//     threw it back with a −1.7 kN spike on the load cell),
// and it keeps the step only if afterwards every part is still that far from everything; otherwise it
// puts the hopper back as it was (positions, orientations, velocities) and takes a step of sim.dt.
// A step that ends with a joint past a stop by more than kStopSlackM is taken back too and tried at
// half its length, down to sim.dt (whose substeps keep it within kStopSlackM: sim/run.cpp).
// Contacts, stances, slips and every fall by contact are therefore met at the step sim.dt, exactly as
// without the flight step. After a flight step the body, the leg and the centre of mass are put where
// their mean velocity over the step takes them (trapezoid_positions): ODE's integrator advances them
// by the end velocity, which under gravity and the held hip torque is a first-order error (g h²/2 in
// height, and the leg's turn per tick h/t too large), so that the flight does not depend on the step.
// docs/performance.md ("The flight step") has the study behind the default.
#include <algorithm>
#include <cmath>

#include "model/feet.h"
#include "sim/run.h"

namespace hop {

double SimWorld::clearance(double horizon) const {
  double gap = 1e300;
  for (int gi = 0; gi < model.n_geoms; ++gi) {
    const HopperGeom& hg = model.geoms[gi];
    dReal box[6];
    dGeomGetAABB(hg.geom, box);
    // how far any point of the part can move in `horizon`: the body's speed, its spin times the
    // farthest corner of the box from the body's centre, and a fall under gravity
    const dReal* p = dBodyGetPosition(hg.body);
    const dReal* v = dBodyGetLinearVel(hg.body);
    const dReal* w = dBodyGetAngularVel(hg.body);
    const double rx = std::max(std::fabs(box[0] - p[0]), std::fabs(box[1] - p[0]));
    const double ry = std::max(std::fabs(box[2] - p[1]), std::fabs(box[3] - p[1]));
    const double speed = std::hypot(v[0], v[1]) + std::fabs(w[2]) * std::hypot(rx, ry);
    const double reach = speed * horizon + 0.5 * sim.gravity * horizon * horizon;
    const double ground = ground_max_height(*terrain, box[0] - reach, box[1] + reach, &segment_hint_[gi]);
    gap = std::min(gap, box[2] - reach - ground);
    for (std::size_t k = 0; k < obstacle_geoms_.size(); ++k) {
      dReal ob[6];
      dGeomGetAABB(obstacle_geoms_[k], ob);
      // a moving obstacle closes the gap by its own travel too
      const double move = std::fabs(terrain->obstacles[k].vx) * horizon;
      const double sep = std::max({ob[0] - box[1], box[0] - ob[1], ob[2] - box[3], box[2] - ob[3]});
      gap = std::min(gap, sep - reach - move);
    }
  }
  return gap;
}

WorldSnapshot SimWorld::snapshot() const {
  WorldSnapshot s;
  s.n = hopper_bodies(model, s.body);
  for (int i = 0; i < s.n; ++i) {
    std::copy_n(dBodyGetPosition(s.body[i]), 3, s.pos[i]);
    std::copy_n(dBodyGetRotation(s.body[i]), 12, s.rot[i]);
    std::copy_n(dBodyGetLinearVel(s.body[i]), 3, s.vel[i]);
    std::copy_n(dBodyGetAngularVel(s.body[i]), 3, s.avel[i]);
  }
  s.t = t;
  s.steps = steps;
  s.last_dt = last_dt;
  s.leg_feedback = leg_feedback;
  return s;
}

void SimWorld::restore(const WorldSnapshot& s) {
  for (int i = 0; i < s.n; ++i) {
    dBodySetPosition(s.body[i], s.pos[i][0], s.pos[i][1], s.pos[i][2]);
    dBodySetRotation(s.body[i], s.rot[i]);
    dBodySetLinearVel(s.body[i], s.vel[i][0], s.vel[i][1], s.vel[i][2]);
    dBodySetAngularVel(s.body[i], s.avel[i][0], s.avel[i][1], s.avel[i][2]);
  }
  t = s.t;
  steps = s.steps;
  last_dt = s.last_dt;
  leg_feedback = s.leg_feedback;
  state_set();
}

namespace {

// how far position x (rate v) is past [lo, hi] after `horizon`: a joint already on a stop has it
// engaged (ODE holds it from this step on), so only one inside its stops can overshoot further
double past_stops(double x, double v, double lo, double hi, double horizon) {
  const double now = std::max(x - hi, lo - x);
  if (now >= 0) return now;
  const double later = x + v * horizon;
  return std::max(later - hi, lo - later);
}

}  // namespace

double stop_overshoot(const RunModel& m, const SimWorld& w, double horizon) {
  const HopperModel& hm = w.model;
  const SimWorld::JointReadings& j = w.joints();
  // the leg slider: past its top stop (full extension) or its bottom stop
  const double leg = past_stops(j.leg_x, j.leg_rate, dJointGetPistonParam(hm.slider, dParamLoStop),
                                dJointGetPistonParam(hm.slider, dParamHiStop), horizon);
  // the foot joint: its turn past a stop, at the foot's farthest point
  const double rate = dBodyGetAngularVel(hm.foot_body)[2] - dBodyGetAngularVel(hm.foot_parent)[2];
  const double foot = past_stops(j.foot_deflection, rate, dJointGetAMotorParam(hm.ankle_stops, dParamLoStop),
                                 dJointGetAMotorParam(hm.ankle_stops, dParamHiStop), horizon);
  return std::max(leg, foot * foot_stop_lever(hm, m.setup.feet));
}

long flight_steps(const RunModel& m, const SimWorld& w, const RunState& s) {
  const SimParams& sp = m.setup.sim;
  if (!(sp.flight_dt > sp.dt) || w.n_contacts > 0) return 1;
  // a leg held shortened in flight is off its stop, on its spring and the servo's damping (at
  // 2·√(k/m_u), about 190 /s): not what the longer step is for
  if (m.loop.controller.flight_shortening_m > 0) return 1;
  // up to the next controller tick and no further than the end of the run
  long n = std::min(std::lround(sp.flight_dt / sp.dt), steps_to_next_tick(m.loop, s.ctl));
  n = std::min(n, static_cast<long>(std::floor((m.setup.duration_s - w.t) / sp.dt + 1e-6)));
  if (n <= 1) return 1;
  // the longest of n, n/2, n/4, ... (while above 1) that keeps every part clear and every joint off
  // its stops. Both tests only get harder with a longer step (the reach grows with it, and the
  // highest ground under a wider span is no lower), so when the longest fails the shortest is tried
  // next: near the ground, where it fails too, that saves the tries in between
  const auto fits = [&](long k) {
    const double h = sp.dt * static_cast<double>(k);
    return w.clearance(h) > sp.flight_margin_m && stop_overshoot(m, w, h) <= kStopSlackM;
  };
  if (fits(n)) return n;
  long shortest = n;
  while (shortest / 2 > 1) shortest /= 2;
  if (shortest == n || !fits(shortest)) return 1;
  for (long k = n / 2; k > shortest; k /= 2)
    if (fits(k)) return k;
  return shortest;
}

namespace {

/// What a flight step changes and its take-back puts back: the world (bodies, clock, the leg's stop
/// force) and the control loop's state.
struct BeforeFlight {
  WorldSnapshot world;
  ControlState ctl;
};

/// The take-back stage: the world and the control loop as they were before the flight step. The
/// commands, the leg force applied and the step counts are left: the step that follows sets them.
void take_back(SimWorld& w, RunState& st, const BeforeFlight& s) {
  w.restore(s.world);
  st.ctl = s.ctl;
}

}  // namespace

void flight_step(const RunModel& m, SimWorld& w, RunState& s, long periods) {
  // kept only if every part is still clear of everything after it (else one servo period) and no
  // joint has gone past a stop (else half the step, down to one period)
  const BeforeFlight before{w.snapshot(), s.ctl};
  for (long n = periods;;) {
    advance(m, w, s, n);
    if (n == 1) return;
    const bool clear = w.clearance(0.0) > m.setup.sim.flight_margin_m;
    if (clear && stop_overshoot(m, w, 0.0) <= kStopSlackM) return;
    take_back(w, s, before);
    if (s.n_taken_back < RunState::kMaxTakenBack) s.taken_back[s.n_taken_back++] = n;
    n = clear && n > 2 ? n / 2 : 1;
  }
}

}  // namespace hop
