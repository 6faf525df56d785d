// evaluate.h: one recorded run -> its runs.csv row, strides and events.
//
// Pure functions over a RunRecord (no physics). Touchdown and liftoff come from the foot-contact
// flag, debounced by eval.contact_debounce_s; see docs/evaluation.md for every definition.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "terrain/terrain.h"
#include "params.h"
#include "record.h"
#include "rows.h"

namespace hop {

/// Everything the evaluator writes for one run; strides and events sorted by stride and t.
struct RunEvaluation {
  RunRow run;
  std::vector<StrideRow> strides;
  std::vector<EventRow> events;
};

/// Evaluates one run against the terrain it ran on.
RunEvaluation evaluate_run(const RunRecord& rec, const Terrain& terrain, const EvalParams& p);

/// One stance as found by the debounced contact flag: samples [touchdown, liftoff).
struct Stance {
  std::size_t touchdown = 0;  ///< first sample of the stance
  std::size_t liftoff = 0;    ///< first sample after it (samples.size() when the run ends in stance)
};

/// Debounced stances: the raw contact flag must hold for `touchdown_samples` samples in a row to
/// make a touchdown, and be absent for `liftoff_samples` (default: the same) to make a liftoff; each
/// dated at the first sample of that run. A shorter break in contact (a bounce) stays in the stance.
/// Runs are counted in record periods (ServoSample::steps), so a flight step's sample counts for the
/// periods it stands for.
std::vector<Stance> find_stances(const std::vector<ServoSample>& s, int touchdown_samples, int liftoff_samples = -1);

/// Seed of a run's surrogate shuffles: a hash of (terrain, foot, variant), the same in `run` and
/// in `report`.
std::uint64_t chaos_seed(int terrain, const std::string& foot, const std::string& variant);

/// Recomputes a run's stride_* columns and `chaotic` from its strides.csv rows (any order); gives
/// exactly what evaluate_run wrote, since both use the lengths as rounded in strides.csv.
void recompute_stride_metrics(RunRow& run, const std::vector<StrideRow>& its_strides, const EvalParams& p);

/// Cause code written in events.csv `value` for fall and sim_error events: the FallCause number
/// (1 body_contact, 2 tilt, 3 collapse, 4 stall, 5 sim_error).
int fall_cause_code(FallCause c);

}  // namespace hop
