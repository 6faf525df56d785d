// run.h: one run as a model, a state and stages (after MuJoCo's mjModel / mjData split).
//
// A run is three things (docs/architecture.md, "The run's stages"):
//   - the SimWorld (sim/world.h): the ODE world. ODE keeps each body's position and velocity behind
//     the handle that built it, so the world is both the built hopper (its bodies, joints and geoms,
//     never rebuilt during the run) and the physics' dynamic state (the bodies' state, this step's
//     contacts, the time); it is the one mutable object that is neither model nor plain data;
//   - the RunModel: what does not change during a run — the set-up, the terrain, the control loop's
//     constants and what is derived once from the built hopper (its bodies and masses, the energy
//     bound, the end of the leg's travel). Built once, then const;
//   - the RunState: the harness's own variables — controller state, commands, sensor readings,
//     contact timers, the record being written — a plain struct.
// The stages are functions over (const RunModel&, SimWorld&, RunState&); one harness step is
//   control -> actuate -> step -> sense -> record -> end
// (the start state is sensed once before the first), and a flight step (a longer step in free
// flight) is one that the take-back stage undoes when it ends too near the ground
// (sim/flight_step.cpp).
#pragma once

#include <string>

#include "control/control_loop.h"
#include "sim/simulation.h"
#include "sim/world.h"

namespace hop {

/// Where the ground pushes the foot, summed over a step's contacts (sim/sensors.cpp).
struct FootContact {
  double fx = 0, fy = 0;   ///< N, total ground force on the foot parts (world frame)
  double arm_fn = 0;       ///< N, normal force on the balance arm
  int main = -1;           ///< the foot contact with the largest normal force, -1 = none
  double max_depth = 0;    ///< m, deepest penetration of a foot part
};

/// The ground and leg forces of the earlier substeps of a servo period (the sensors read their mean).
struct PeriodSums {
  double fx = 0, fy = 0, arm_fn = 0, max_depth = 0, leg_force = 0;
  int n = 0;
};

/// What does not change during a run.
struct RunModel {
  SimSetup setup;                  ///< the hopper, feet, controller, sim and solver parameters, the length
  const Terrain* terrain = nullptr;
  ControlLoopParams loop;          ///< the control loop's constants (from the setup and the built hopper)
  double trace_period = 0;         ///< s, 0 = no trace
  double energy_limit = 0;         ///< J, above the local ground: beyond it the run is a sim_error
  double end_of_travel_x = 0;      ///< m, slider position at which the leg is at the end of its travel
  double weight_n = 0;             ///< N, the hopper's weight
  /// The hopper's bodies and their masses, for the divergence checks.
  int n_bodies = 0;
  dBodyID bodies[kMaxHopperBodies] = {};
  double body_mass[kMaxHopperBodies] = {}, body_izz[kMaxHopperBodies] = {};
};

/// What changes during a run besides the ODE world: a plain struct.
struct RunState {
  ControlState ctl;               ///< the control loop's state (held commands, tick clock, adaptive K)
  Actuation act;                  ///< the commands of the last control stage
  SensorReadings sensors;         ///< what the sensors read after the last physics step
  FootContact contact;            ///< the ground forces the sensors read (the servo period's mean)
  PeriodSums period;              ///< the earlier substeps of this servo period
  double leg_axial_applied = 0;   ///< N, spring + bumper + damping + thrust applied in the last step
  double contact_since = -1;      ///< s, when the present contact began (-1: none)
  int substeps = 1;               ///< physics steps of the last harness step
  long step_periods = 1;          ///< servo periods of the last physics step (> 1: a flight step)
  /// the flight steps of the last harness step that were taken back, their servo periods in the
  /// order tried (at most 8, 4, 2: each try halves); BM_OdeStepOnly replays them
  static constexpr int kMaxTakenBack = 4;
  long taken_back[kMaxTakenBack] = {};
  int n_taken_back = 0;
  double hip_x = 0, hip_y = 0;    ///< m, the hip after the last step (read once for the record and the rules)
  int hip_segment = 0;            ///< the terrain segment under the hip at its last query (a search hint)
  double next_trace = 0;          ///< s, when the next trace row is due
  double last_unloaded_t = 0;     ///< s, the last time the foot was not loaded (the stall rule)
  double arm_touch_since = -1;    ///< s, when the present arm touch began (-1: none)
  bool ended = false;
  RunResult result;               ///< the record (and trace) written so far; record.end once ended
};

// --- set-up (sim/run.cpp) ---------------------------------------------------------------------------
/// Builds the hopper in w at its start pose over the run-up and returns the run's model.
RunModel build_run_model(const Terrain& terrain, const SimSetup& setup, const RunOptions& opt, SimWorld& w);
/// The state at the start: the controller's start, the record's header, the first sensor readings
/// (and the start pose as the first trace row).
RunState start_state(const RunModel& m, SimWorld& w);

// --- the stages -------------------------------------------------------------------------------------
/// sense (sim/sensors.cpp): contacts, the servo period's mean forces, joint and body readings, the
/// foot's ground angle, the hip.
void sense(const RunModel& m, SimWorld& w, RunState& s);
/// control (sim/run.cpp): the control loop over `periods` servo periods (controller_tick).
void control(const RunModel& m, RunState& s, long periods);
/// actuate (sim/run.cpp): the hip torque tb and the hop force plus the model's own springs (leg,
/// foot joints), for the next physics step; a benchmark replays recorded commands with it.
void actuate(const RunModel& m, SimWorld& w, RunState& s, double tb, double thrust);
/// step (sim/run.cpp): the physics over `periods` servo periods under the commands actuate applied:
/// one flight step, or one period in touchdown_substeps physics steps (each later substep actuated
/// again with the held commands, its forces summed by sense_substep).
void step(const RunModel& m, SimWorld& w, RunState& s, long periods);
/// control, actuate and step over `periods` servo periods (sim/run.cpp).
void advance(const RunModel& m, SimWorld& w, RunState& s, long periods);
/// sense, for a substep that is not the servo period's last (sim/sensors.cpp): adds its ground and
/// leg forces to s.period, whose mean the sensors read at the period's end.
void sense_substep(const SimWorld& w, RunState& s);
/// m/s, tangential speed of the last step's contact i (the robot part's material point at the
/// contact, relative to the ground or to the obstacle it touches), along the ground (sim/sensors.cpp).
double contact_tangential_speed(const SimWorld& w, int i);
/// m/s, the slip speed the evaluation reads: the tangential speed of the foot's slowest contact
/// point that carries load, 0 when loaded points move in opposite directions (sim/sensors.cpp): a
/// rocking or rolling foot holds at its pivot. Not a sensor: the controller reads foot_slip_speed.
double ground_slip_speed(const SimWorld& w);
/// record (sim/record.cpp): the servo sample of this step, and a trace row when one is due.
void record(const RunModel& m, SimWorld& w, RunState& s);
/// A trace row of the present state with the sample smp's forces (sim/record.cpp).
void record_trace(const RunModel& m, const SimWorld& w, RunState& s, const ServoSample& smp);
/// end (sim/falls.cpp): the fall rules, divergence and the end of the terrain or time; true (and
/// result.record.end filled in) once the run has ended.
bool end_of_run(const RunModel& m, const SimWorld& w, RunState& s);
/// Ends the run as sim_error with `msg` (an exception escaped a stage; sim/falls.cpp).
void fail(const SimWorld& w, RunState& s, const std::string& msg);

/// Physics steps for the next servo period of sim.dt: sim.touchdown_substeps while a landing is
/// resolved or a joint would pass a stop by more than kStopSlackM (an impact on a stop),
/// sim.slide_substeps while loaded parts slide or are about to (the larger if both), else 1
/// (sim/run.cpp).
int touchdown_substeps(const RunModel& m, const SimWorld& w, const RunState& s);
/// Servo periods the next physics step may take: sim.flight_dt / sim.dt in free flight, else 1
/// (sim/flight_step.cpp).
long flight_steps(const RunModel& m, const SimWorld& w, const RunState& s);
/// m, how far a joint would be past one of its stops after `horizon` s at its present rate (0: how
/// far it is now; <= 0 inside its stops): the leg slider's stops, and the foot joint's as the turn
/// past them times the foot's lever (foot_stop_lever). ODE engages a stop only in the step after the
/// joint has passed it, so a step overshoots by the joint's rate times the step; a joint already on
/// a stop (engaged) counts with its present overshoot only (sim/flight_step.cpp).
double stop_overshoot(const RunModel& m, const SimWorld& w, double horizon);
/// m, the overshoot past a joint stop a step may leave (stop_overshoot): a longer flight step is taken
/// back and a servo period that would pass it is taken in substeps.
constexpr double kStopSlackM = 0.001;
/// A flight step of `periods` servo periods, taken back (take_back) and replaced by one period when it
/// ends within sim.flight_margin_m of the ground or an obstacle (sim/flight_step.cpp).
void flight_step(const RunModel& m, SimWorld& w, RunState& s, long periods);

/// One harness step: (flight step | control, step), sense, record, end; false once the run has ended.
bool harness_step(const RunModel& m, SimWorld& w, RunState& s);

/// A run in progress: its world, its model and its state, built in that order.
struct SimRun {
  SimRun(const Terrain& terrain, const SimSetup& setup, const RunOptions& opt);
  /// The world keeps a pointer to its terrain: a temporary one would be gone after this line.
  SimRun(const Terrain&& terrain, const SimSetup& setup, const RunOptions& opt) = delete;

  /// One physics step of the full harness; false once the run has ended (see state.result.record.end).
  bool harness_step() { return hop::harness_step(model, w, state); }
  /// Runs to the end; fills state.result.record.end.
  void run();

  SimWorld w;
  const RunModel model;
  RunState state;
};

/// Passive axial force of the leg (N, > 0 extends it) at slider position x (m, <= 0 when
/// compressed) and rate v: the spring, plus the rubber bumper over the last leg_bumper_travel of
/// the travel (its damping acts only while it is being compressed further).
double leg_passive_force(const HopperParams& hp, double x, double v);

}  // namespace hop
