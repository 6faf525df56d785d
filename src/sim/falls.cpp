// falls.cpp: how a run ends — divergence (sim_error), the fall rules, the end of terrain or time.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/sim_world.h"
#include "util/units.h"

namespace hop {

namespace {

bool finite3(const dReal* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

}  // namespace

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

bool SimRun::diverged(double ground) {
  // one pass over the bodies: a non-finite state, the fastest turn, and the energy above the ground
  // under the hip (kinetic plus potential: a climb does not count); reported in that order
  bool finite = true;
  double spin = 0, energy = 0;
  for (int i = 0; i < n_bodies_; ++i) {
    const dReal* p = dBodyGetPosition(bodies_[i]);
    const dReal* v = dBodyGetLinearVel(bodies_[i]);
    const dReal* a = dBodyGetAngularVel(bodies_[i]);
    finite = finite && finite3(p) && finite3(v) && finite3(a);
    spin = std::max(spin, std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]));
    const double m = body_mass_[i];
    energy += 0.5 * m * (v[0] * v[0] + v[1] * v[1]) + 0.5 * body_izz_[i] * a[2] * a[2] +
              m * setup.sim.gravity * (p[1] - ground);
  }
  if (!finite) {
    end(Outcome::sim_error, FallCause::sim_error, "non-finite body state (NaN or infinity)");
    return true;
  }
  // a body turning more than max_turn_per_step: the integration is meaningless, and the next step
  // may reach NaN inside dWorldStep, where ODE's error (dNormalize4) aborts the process instead of
  // ending the run (the exception cannot unwind through ODE's stepper jobs)
  if (spin * w.last_dt > setup.sim.max_turn_per_step) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "runaway rotation: a body turns more than %.3g rad per step",
                  setup.sim.max_turn_per_step);
    end(Outcome::sim_error, FallCause::sim_error, buf);
    return true;
  }
  if (energy > energy_limit_) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "runaway energy: %.3g J above the ground (limit %.3g J = sim.max_energy_ratio x weight x leg length)", energy, energy_limit_);
    end(Outcome::sim_error, FallCause::sim_error, buf);
    return true;
  }
  return false;
}

bool SimRun::fell(double ground) {
  const SimParams& sp = setup.sim;
  if (std::fabs(s_.body_pitch) > sp.max_tilt_deg * kPi / 180.0) {
    end(Outcome::fell, FallCause::tilt, "");
    return true;
  }
  if (hip_y_ - ground < sp.collapse_fraction * setup.hopper.leg_rest_length) {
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
  // the ground under the hip, read once for the energy bound and the collapse rule (a non-finite
  // hip gives a NaN here, and diverged ends the run on the non-finite state before using it)
  const double ground = ground_height_at(*w.terrain, hip_x_);
  if (diverged(ground) || fell(ground)) return true;
  // end of terrain or of time
  const double hx = hip_x_;
  if (hx >= w.terrain->x_max() - setup.sim.end_margin_m || hx <= w.terrain->x_min() + setup.sim.start_margin_m ||
      w.t + 0.5 * w.sim.dt >= setup.duration_s) {
    end(Outcome::completed, FallCause::none, "");
    return true;
  }
  return false;
}

}  // namespace hop
