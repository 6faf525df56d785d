// simulation.h: one (terrain, foot, variant) run of the ODE hopper — the interface the batch
// runner calls.
//
// Thread safety: ode_init_process() once before any parallel region, ode_init_thread() once in each
// worker thread; then simulate_run may run in many threads at once, each result bit-identical to a
// sequential run (dWorldStep uses no random numbers; one world and threading object per run; no
// shared mutable state).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "control/params.h"
#include "eval/record.h"
#include "eval/trace.h"
#include "model/params.h"
#include "sim/params.h"
#include "terrain/terrain.h"
#include "util/foot.h"

namespace hop {

/// Once per process, before any parallel region: dInitODE2, error handlers, the terrain geom class.
void ode_init_process();
/// Once in each worker thread (dAllocateODEDataForThread).
void ode_init_thread();

/// Everything a run needs besides its terrain: the model, the controller, the solver and the length.
/// A perturbation of a run's start state (`batch.jitter`): added to the start pose.
struct StartJitter {
  double x_m = 0;          ///< hip x, m
  double height_m = 0;     ///< start height above the ground, m
  double pitch_rad = 0;    ///< body pitch, rad
  double leg_rad = 0;      ///< leg angle, rad
  double vx_m_s = 0;       ///< forward speed, m/s
};

struct SimSetup {
  Foot foot = Foot::C;
  std::string variant = "base";    ///< recorded in the run record
  HopperParams hopper;
  FeetParams feet;
  ControllerParams controller;
  SimParams sim;                   ///< stepping, solver constants and the fall rules
  SolverParams solver;             ///< joint stops and contact constants of the model
  double duration_s = kDefaultRunDurationS;  ///< s, the run ends here at the latest
  StartJitter jitter;              ///< perturbation of the start state (batch.jitter), 0 = none
};

/// Per-run options.
struct RunOptions {
  double trace_period_s = 0;    ///< 0 = no trace
};

/// A run's record (for the evaluator) and its optional trace.
struct RunResult {
  RunRecord record;
  std::vector<TraceSample> trace;
};

/// Runs the hopper on `terrain`, from the run-up until the first fall, the end of the terrain or
/// setup.duration_s. Never throws for a failing simulation: NaN, runaway energy or an ODE error
/// end the run as Outcome::sim_error.
/// Falls (sim/falls.cpp): tilt beyond sim.max_tilt_deg; collapse (hip below sim.collapse_fraction
/// × leg rest length above the ground under it); stall (no liftoff for sim.stall_s, outcome
/// `stalled`); body contact: the arm may touch (counted) unless its normal force exceeds
/// sim.arm_touch_force or one touch lasts longer than sim.arm_touch_s.
RunResult simulate_run(const Terrain& terrain, const SimSetup& setup, const RunOptions& opt = {});

/// A stable 64-bit hash (FNV-1a) of every sample's fields and the run end (determinism checks).
std::uint64_t record_hash(const RunRecord& r);

}  // namespace hop
