// simulation.h: one (terrain, foot, variant) run of the ODE hopper — the interface the batch
// runner and the CLI call.
//
// Thread safety: ode_init_process() once before any parallel region, ode_init_thread() once in each
// worker thread; then simulate_run may run in many threads at once, each result bit-identical to a
// sequential run (dWorldStep, one world and threading object per run, no shared mutable state).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "../eval/record.h"
#include "../terrain/terrain.h"
#include "config.h"
#include "trace.h"

namespace hop {

/// Once per process, before any parallel region: dInitODE2, error handlers, the terrain geom class.
void ode_init_process();
/// Once in each worker thread (dAllocateODEDataForThread).
void ode_init_thread();

/// Per-run options.
struct RunOptions {
  std::uint64_t seed = 0;       ///< the run's seed (dRandSetSeed)
  double trace_period_s = 0;    ///< 0 = no trace
};

/// A run's record (for the evaluator) and its optional trace.
struct RunResult {
  RunRecord record;
  std::vector<TraceSample> trace;
};

/// Runs the hopper with foot 'A', 'B' or 'C' on `terrain` with the variant-resolved `cfg`, from the
/// run-up until the first fall, the end of the terrain or cfg.batch.duration_s. Never throws for a
/// failing simulation: NaN, runaway energy or an ODE error end the run as Outcome::sim_error.
/// Falls: tilt beyond eval.max_tilt_deg; collapse (hip below eval.collapse_fraction × leg rest length
/// above the ground under it); stall (no liftoff for eval.stall_s, outcome `stalled`); body contact:
/// the arm may touch (counted) unless its normal force exceeds sim.arm_touch_force or one touch
/// lasts longer than sim.arm_touch_s.
RunResult simulate_run(const Terrain& terrain, char foot, const Config& cfg, const std::string& variant,
                       const RunOptions& opt);

/// A stable 64-bit hash (FNV-1a) of every sample's fields and the run end (determinism checks).
std::uint64_t record_hash(const RunRecord& r);

}  // namespace hop
