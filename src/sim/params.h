// sim/params.h: [sim] — physics stepping, contact switching and the fall rules of a run.
//
// Every field is a config key; its range and doc are in the key table (src/config/keys_hopper.cpp).
#pragma once

namespace hop {

/// s, how long a run lasts at most: the one default of batch.duration_s (BatchParams) and of a
/// SimSetup built without a config.
inline constexpr double kDefaultRunDurationS = 100.0;

/// Physics stepping, the solver's constants and the fall rules ([sim]; the fall thresholds are keyed eval.*).
struct SimParams {
  double dt = 0.001;               ///< s, physics step (dWorldStep)
  /// s, the longer step of free flight: taken when no part of the hopper can reach the ground or an
  /// obstacle within it (sim/flight_step.cpp); a whole multiple of dt; at most dt (0): every step is dt
  double flight_dt = 0.008;
  double flight_margin_m = 0.01;   ///< m, clearance every part keeps from the ground through a flight step
  /// physics steps per sim.dt while a landing is resolved: the first touchdown_window_s of every
  /// contact, and a step in which a part can come to touch (touchdown_substeps, sim/run.cpp); 1: none
  int touchdown_substeps = 2;
  double touchdown_window_s = 0.01;  ///< s, how long after a contact begins its steps are substeps
  /// physics steps per sim.dt while the parts that slide on the ground (friction state sliding, mu_k
  /// in use) or hold with friction of at least slide_near_limit × their Coulomb bound bear more than
  /// slide_load together (touchdown_substeps, sim/run.cpp); 1: none. 8, 20 N and 0.75 make the default
  /// batch agree with 8 substeps in all contact (falls, and 35 of 36 paired intervals) and the paper
  /// scenarios' falls with 8 or 16, for about a tenth of the batch's throughput (docs/performance.md,
  /// "Substeps where a slip starts or goes on")
  int slide_substeps = 8;
  double slide_load = 20.0;        ///< N, those parts' normal force above which sim.slide_substeps apply
  double slide_near_limit = 0.75;  ///< 1, friction / its bound from which a holding part counts (1: sliding only)
  double stick_speed = 0.01;       ///< m/s, a sliding part sticks again below this (docs/controller.md, contact friction)
  double slide_speed = 0.02;       ///< m/s, a part faster than this slides (also: static friction at its limit)
  double arm_touch_force = 300.0;  ///< N, an arm touch above this normal force is a body-contact fall
  double arm_touch_s = 0.3;        ///< s, an arm touch longer than this is a body-contact fall
  // a hop at the commanded height has about 1.2 × M·g·L0 above the ground (kinetic plus potential);
  // 20 × is a 20 m hop or 20 m/s: reached only by a diverging simulation, and reachable by one
  double max_energy_ratio = 20.0;  ///< 1, energy above the local ground / (M·g·L0) beyond which the run is a sim_error
  // fall rules (config keys eval.max_tilt_deg, eval.collapse_fraction, eval.stall_s)
  double max_tilt_deg = 60;        ///< deg, body tilt beyond which the hopper has fallen
  double collapse_fraction = 0.3;  ///< 1, hip lower than this × leg rest length above the ground = collapse
  double stall_s = 3.0;            ///< s without liftoff = stall
  // solver constants
  double gravity = 9.81;           ///< m/s², downwards
  double world_erp = 0.2;          ///< 1, ODE world error reduction (joint drift correction per step)
  double world_cfm = 1e-9;         ///< ODE world constraint force mixing
  double end_margin_m = 0.5;       ///< m, the run completes when the hip is this far from the terrain's end
  double start_margin_m = 0.1;     ///< m, ... or this far from its start (running backwards)
  double max_turn_per_step = 2.0;  ///< rad, a body turning more per step is a diverging simulation
};

}  // namespace hop
