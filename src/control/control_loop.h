// control_loop.h: everything the hopper's computer does in one servo step, as a pure function.
//
// Each servo (physics) step: the locomotion controller runs when its period has come round and its
// commands (the law, the balance torque) are held in between; while the stance law is in force and
// the foot carries load (ankle sensor and leg load cell above the touchdown load, read every servo
// step) the leg servo sets the hop thrust from the sensed hop energy (hop_thrust); the adaptive friction
// estimate (when on) is updated from the sensed foot slip; the anti-slip layer, with the final
// authority, clips the balance torque to the friction cone while the foot is loaded. The loop's memory is a value (ControlState) that goes in and comes
// out: nothing is hidden, and the loop runs without a physics engine (tests/control/).
#pragma once

#include "control/anti_slip.h"
#include "control/controller.h"
#include "control/params.h"

namespace hop {

/// The loop's fixed parameters: the controller, what it knows of the machine, the servo timing.
struct ControlLoopParams {
  ControllerParams controller;
  MachineModel machine;
  double dt = 0.001;       ///< s, servo step (the physics step)
  long control_every = 50; ///< servo steps per locomotion-controller tick
  long bound_every = 1;    ///< servo steps per anti-slip bound update
};

/// Builds the loop parameters; the periods are rounded to whole servo steps (at least one).
ControlLoopParams make_control_loop(const ControllerParams& c, const MachineModel& m, double dt);

/// What the loop remembers from one servo step to the next.
struct ControlState {
  long step = 0;          ///< servo steps done
  Commands held;          ///< the locomotion controller's last commands
  AdaptiveK adaptive;     ///< the adaptive friction estimate
  TorqueBounds bounds;    ///< anti-slip bounds, held between updates
};

/// What the loop sends to the actuators this servo step, and what it knows about it.
struct Actuation {
  double tb = 0;         ///< N·m, balance torque applied (after the anti-slip layer)
  double thrust = 0;     ///< N, hop actuator force applied
  bool clipped = false;  ///< the anti-slip layer changed Tb
  double k_used = 0;     ///< the anti-slip K in use
};

/// The loop's state at the start of a run, and the actuation before the first step.
ControlState control_start(const ControlLoopParams& p);
Actuation idle_actuation(const ControlLoopParams& p, const ControlState& s);

/// One servo step: (parameters, state, sensors) -> (next state, actuation). A physics step of
/// `steps` servo periods (a flight step, sim/flight_step.cpp) counts as that many servo steps; it
/// must not pass over a controller tick (steps_to_next_tick).
struct ControlTick {
  ControlState state;
  Actuation out;
};
ControlTick controller_tick(const ControlLoopParams& p, const ControlState& state, const SensorReadings& s,
                            long steps = 1);
/// Servo periods from this step to the next locomotion-controller tick: a physics step of up to this
/// many periods passes over no tick.
long steps_to_next_tick(const ControlLoopParams& p, const ControlState& state);

}  // namespace hop
