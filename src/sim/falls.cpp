// falls.cpp: how a run ends — divergence (sim_error), the fall rules, the end of terrain or time.
#include <cmath>
#include <cstdio>

#include "sim/sim_world.h"
#include "util/units.h"

namespace hop {

namespace {

bool finite3(const dReal* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

}  // namespace

double SimRun::energy_above_ground() const {
  // kinetic energy plus potential energy above the ground under the hip: a climb does not count
  double hx, hy;
  hip_point(w.model, &hx, &hy);
  double ground = ground_height_at(*w.terrain, hx);
  dBodyID bodies[kMaxHopperBodies];
  double e = 0;
  for (int i = 0, n = hopper_bodies(w.model, bodies); i < n; ++i) {
    dMass m;
    dBodyGetMass(bodies[i], &m);
    const dReal* v = dBodyGetLinearVel(bodies[i]);
    const dReal* a = dBodyGetAngularVel(bodies[i]);
    const dReal* p = dBodyGetPosition(bodies[i]);
    e += 0.5 * m.mass * (v[0] * v[0] + v[1] * v[1]) + 0.5 * m.I[10] * a[2] * a[2] +
         m.mass * setup.sim.gravity * (p[1] - ground);
  }
  return e;
}

void SimRun::end(Outcome o, FallCause c, const std::string& msg) {
  ended_ = true;
  RunEnd& e = result.record.end;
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

void SimRun::fail(const std::string& msg) {
  result.record.end = RunEnd{};
  RunEnd& e = result.record.end;
  e.outcome = Outcome::sim_error;
  e.cause = FallCause::sim_error;
  e.sim_time_s = e.fall_time_s = w.t;
  e.physics_steps = w.steps;
  e.message = msg;
  ended_ = true;
}

bool SimRun::diverged() {
  dBodyID bodies[kMaxHopperBodies];
  const int n = hopper_bodies(w.model, bodies);
  for (int i = 0; i < n; ++i) {
    dBodyID b = bodies[i];
    if (!finite3(dBodyGetPosition(b)) || !finite3(dBodyGetLinearVel(b)) || !finite3(dBodyGetAngularVel(b))) {
      end(Outcome::sim_error, FallCause::sim_error, "non-finite body state (NaN or infinity)");
      return true;
    }
  }
  // a body turning more than max_turn_per_step: the integration is meaningless, and the next step
  // may reach NaN inside dWorldStep, where ODE's error (dNormalize4) aborts the process instead of
  // ending the run (the exception cannot unwind through ODE's stepper jobs)
  for (int i = 0; i < n; ++i) {
    const dReal* av = dBodyGetAngularVel(bodies[i]);
    if (std::sqrt(av[0] * av[0] + av[1] * av[1] + av[2] * av[2]) * w.last_dt > setup.sim.max_turn_per_step) {
      char buf[120];
      std::snprintf(buf, sizeof buf, "runaway rotation: a body turns more than %.3g rad per step",
                    setup.sim.max_turn_per_step);
      end(Outcome::sim_error, FallCause::sim_error, buf);
      return true;
    }
  }
  double e = energy_above_ground();
  if (e > energy_limit_) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "runaway energy: %.3g J above the ground (limit %.3g J = sim.max_energy_ratio x weight x leg length)", e, energy_limit_);
    end(Outcome::sim_error, FallCause::sim_error, buf);
    return true;
  }
  return false;
}

bool SimRun::fell() {
  const SimParams& sp = setup.sim;
  double hx, hy;
  hip_point(w.model, &hx, &hy);
  if (std::fabs(s_.body_pitch) > sp.max_tilt_deg * kPi / 180.0) {
    end(Outcome::fell, FallCause::tilt, "");
    return true;
  }
  if (hy - ground_height_at(*w.terrain, hx) < sp.collapse_fraction * setup.hopper.leg_rest_length) {
    end(Outcome::fell, FallCause::collapse, "");
    return true;
  }
  // the arm may touch (counted by the evaluator), but not hard and not for long
  if (contact_.arm_fn > 0) {
    if (arm_touch_since_ < 0) arm_touch_since_ = w.t;
    if (contact_.arm_fn > sp.arm_touch_force || w.t - arm_touch_since_ > sp.arm_touch_s) {
      end(Outcome::fell, FallCause::body_contact, "");
      return true;
    }
  } else {
    arm_touch_since_ = -1;
  }
  if (!(result.record.samples.back().flags & kFootContact)) last_unloaded_t_ = w.t;
  if (w.t - last_unloaded_t_ > sp.stall_s) {
    end(Outcome::stalled, FallCause::stall, "");
    return true;
  }
  return false;
}

bool SimRun::check_end() {
  if (diverged() || fell()) return true;
  // end of terrain or of time
  double hx, hy;
  hip_point(w.model, &hx, &hy);
  if (hx >= w.terrain->x_max() - setup.sim.end_margin_m || hx <= w.terrain->x_min() + setup.sim.start_margin_m ||
      w.t + 0.5 * w.sim.dt >= setup.duration_s) {
    end(Outcome::completed, FallCause::none, "");
    return true;
  }
  return false;
}

}  // namespace hop
