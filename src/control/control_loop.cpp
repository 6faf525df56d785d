// control_loop.cpp: the servo step — locomotion controller at its period, adaptive K, anti-slip.
#include "control/control_loop.h"

#include <algorithm>
#include <cmath>

namespace hop {

ControlLoopParams make_control_loop(const ControllerParams& c, const MachineModel& m, double dt) {
  ControlLoopParams p;
  p.controller = c;
  p.machine = m;
  p.dt = dt;
  p.control_every = std::max(1L, std::lround(c.control_period_s / dt));
  p.bound_every = c.anti_slip_period_s > 0 ? std::max(1L, std::lround(c.anti_slip_period_s / dt)) : 1;
  return p;
}

ControlState control_start(const ControlLoopParams& p) {
  ControlState s;
  s.adaptive = adaptive_start(p.controller);
  return s;
}

Actuation idle_actuation(const ControlLoopParams& p, const ControlState& s) {
  Actuation a;
  a.k_used = anti_slip_k(p.controller, s.adaptive);
  return a;
}

long steps_to_next_tick(const ControlLoopParams& p, const ControlState& state) {
  return p.control_every - state.step % p.control_every;
}

ControlTick controller_tick(const ControlLoopParams& p, const ControlState& state, const SensorReadings& s,
                            long steps) {
  const ControllerParams& cp = p.controller;
  ControlTick t{state, {}};
  ControlState& next = t.state;
  // locomotion controller at its own period; commands held between ticks
  if (state.step % p.control_every == 0) {
    SensorReadings in = s;
    if (cp.anti_slip) in.cone_k = anti_slip_cone_k(anti_slip_k(cp, state.adaptive), cp.anti_slip_margin);
    next.held = control_step(cp, p.machine, in);
  }
  // the foot is loaded: the anti-slip layer has authority over Tb
  bool loaded = s.foot_axial > cp.touchdown_load;
  // the adaptive estimate learns only while the leg pushes (a toe dragging at liftoff is no limit)
  bool pushing = loaded && s.leg_force > cp.touchdown_load;
  if (cp.friction_adaptive)
    adaptive_update(cp, next.adaptive, {pushing, s.foot_speed, s.ankle_force_ratio}, p.dt * static_cast<double>(steps));
  t.out.k_used = anti_slip_k(cp, next.adaptive);
  t.out.tb = next.held.tb;
  if (cp.anti_slip && loaded) {
    if (state.step % p.bound_every == 0) {
      const FootLevers& levers = p.machine.foot;
      const double k = anti_slip_cone_k(t.out.k_used, cp.anti_slip_margin);
      FootLoad foot;
      if (cp.anti_slip_foot_moment) {
        foot.moment = foot_moment_held(s.foot_moment, s.leg_force, levers.front, levers.back);
        foot.friction_deficit = foot_friction_deficit(foot.moment, k, levers.front, levers.front_mu);
      }
      next.bounds = anti_slip_bounds(s.leg_length, s.leg_force, s.leg_angle - s.ground_angle, k, foot,
                                     cp.anti_slip_moment_margin);
    }
    t.out.tb = anti_slip_clip(next.held.tb, next.bounds, &t.out.clipped);
  }
  // the leg servo: thrust toward the commanded hop height while the stance law is in force, gated at
  // the servo rate on the foot's load (the ankle sensor and the leg's load cell both above the
  // touchdown load). The stance law is held up to 50 ms past liftoff; without the gate a swinging
  // foot that re-compresses the leg in flight gets the full thrust. The load cell alone cannot be
  // the gate: in series with the actuator it reads the actuator's own push on the unsprung mass.
  if (next.held.law == ControlLaw::stance && pushing) t.out.thrust = hop_thrust(cp, p.machine, s);
  // in the air (the foot below the touchdown load) the leg servo may hold the leg shortened
  if (!loaded) t.out.thrust = flight_shortening_thrust(cp, p.machine, s);
  next.step += steps;
  return t;
}

}  // namespace hop
