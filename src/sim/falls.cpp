// falls.cpp: the end stage — how a run ends: divergence (sim_error), the fall rules, the end of the
// terrain or of time.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/run.h"
#include "util/units.h"

namespace hop {

namespace {

bool finite3(const dReal* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

void end(const SimWorld& w, RunState& st, Outcome o, FallCause c, const std::string& msg) {
  st.ended = true;
  RunEnd& e = st.result.record.end;
  e.outcome = o;
  e.cause = c;
  e.sim_time_s = w.t;
  e.physics_steps = w.steps;
  e.message = msg;
  if (o != Outcome::completed) {
    e.fall_time_s = w.t;
    if (w.model.body) {
      double hx, hy;
      hip_point(w.model, &hx, &hy);
      e.fall_x_m = std::isfinite(hx) ? hx : 0.0;
    }
  }
}

}  // namespace

void fail(const SimWorld& w, RunState& st, const std::string& msg) {
  st.result.record.end = RunEnd{};
  RunEnd& e = st.result.record.end;
  e.outcome = Outcome::sim_error;
  e.cause = FallCause::sim_error;
  e.sim_time_s = e.fall_time_s = w.t;
  e.physics_steps = w.steps;
  e.message = msg;
  st.ended = true;
}

namespace {

bool diverged(const RunModel& rm, const SimWorld& w, RunState& st, double ground) {
  // one pass over the bodies: a non-finite state, the fastest turn, and the energy above the ground
  // under the hip (kinetic plus potential: a climb does not count); reported in that order
  bool finite = true;
  double spin2 = 0, energy = 0;  // the fastest turn squared: one square root for all bodies
  for (int i = 0; i < rm.n_bodies; ++i) {
    const dReal* p = dBodyGetPosition(rm.bodies[i]);
    const dReal* v = dBodyGetLinearVel(rm.bodies[i]);
    const dReal* a = dBodyGetAngularVel(rm.bodies[i]);
    finite = finite && finite3(p) && finite3(v) && finite3(a);
    spin2 = std::max(spin2, a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double m = rm.body_mass[i];
    energy += 0.5 * m * (v[0] * v[0] + v[1] * v[1]) + 0.5 * rm.body_izz[i] * a[2] * a[2] +
              m * rm.setup.sim.gravity * (p[1] - ground);
  }
  if (!finite) {
    end(w, st, Outcome::sim_error, FallCause::sim_error, "non-finite body state (NaN or infinity)");
    return true;
  }
  // a body turning more than max_turn_per_step: the integration is meaningless, and the next step
  // may reach NaN inside dWorldStep, where ODE's error (dNormalize4) aborts the process instead of
  // ending the run (the exception cannot unwind through ODE's stepper jobs)
  if (std::sqrt(spin2) * w.last_dt > rm.setup.sim.max_turn_per_step) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "runaway rotation: a body turns more than %.3g rad per step",
                  rm.setup.sim.max_turn_per_step);
    end(w, st, Outcome::sim_error, FallCause::sim_error, buf);
    return true;
  }
  if (energy > rm.energy_limit) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "runaway energy: %.3g J above the ground (limit %.3g J = sim.max_energy_ratio x weight x leg length)", energy, rm.energy_limit);
    end(w, st, Outcome::sim_error, FallCause::sim_error, buf);
    return true;
  }
  return false;
}

bool fell(const RunModel& rm, const SimWorld& w, RunState& st, double ground) {
  const SimParams& sp = rm.setup.sim;
  if (std::fabs(st.sensors.body_pitch) > sp.max_tilt_deg * kPi / 180.0) {
    end(w, st, Outcome::fell, FallCause::tilt, "");
    return true;
  }
  if (st.hip_y - ground < sp.collapse_fraction * rm.setup.hopper.leg_rest_length) {
    end(w, st, Outcome::fell, FallCause::collapse, "");
    return true;
  }
  // the arm may touch (counted by the evaluator), but not hard and not for long
  if (st.contact.arm_fn > 0) {
    if (st.arm_touch_since < 0) st.arm_touch_since = w.t;
    if (st.contact.arm_fn > sp.arm_touch_force || w.t - st.arm_touch_since > sp.arm_touch_s) {
      end(w, st, Outcome::fell, FallCause::body_contact, "");
      return true;
    }
  } else {
    st.arm_touch_since = -1;
  }
  if (!(st.result.record.samples.back().flags & kFootContact)) st.last_unloaded_t = w.t;
  if (w.t - st.last_unloaded_t > sp.stall_s) {
    end(w, st, Outcome::stalled, FallCause::stall, "");
    return true;
  }
  return false;
}

}  // namespace

bool end_of_run(const RunModel& rm, const SimWorld& w, RunState& st) {
  // the ground under the hip, read once for the energy bound and the collapse rule (a non-finite
  // hip gives a NaN here, and diverged ends the run on the non-finite state before using it)
  const double ground = ground_height_near(*w.terrain, st.hip_x, &st.hip_segment);
  if (diverged(rm, w, st, ground) || fell(rm, w, st, ground)) return true;
  // end of terrain or of time
  const double hx = st.hip_x;
  const SimSetup& su = rm.setup;
  if (hx >= w.terrain->x_max() - su.sim.end_margin_m || hx <= w.terrain->x_min() + su.sim.start_margin_m ||
      w.t + 0.5 * w.sim.dt >= su.duration_s) {
    end(w, st, Outcome::completed, FallCause::none, "");
    return true;
  }
  return false;
}

}  // namespace hop
