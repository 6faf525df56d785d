// adaptive.h: `batch.sampler = "adaptive"` — a batch run in rounds of batch.round_size terrains; before
// each round every terrain class's next difficulties are chosen by the Psi method (eval/psi.h) from
// the results of all earlier rounds, one difficulty per terrain for every design (foot, variant).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "batch/batch.h"
#include "batch/output.h"
#include "eval/rows.h"

namespace hop {

/// Whether a plan samples its difficulties adaptively.
inline bool is_adaptive(const BatchPlan& plan) { return plan.config.batch.sampler == "adaptive"; }

/// Whether a plan's difficulties are not the config's levels: chosen (adaptive) or another batch's
/// (batch.difficulties_from). Its batch's own terrains.csv then says what they were.
inline bool has_chosen_difficulties(const BatchPlan& plan) {
  return is_adaptive(plan) || !plan.config.batch.difficulties_from.empty();
}

/// Refuses (UsageError) what an adaptive batch cannot do: terrain files, batch.levels = 0.
void check_adaptive(const BatchPlan& plan);

/// The rows of runs of round `round` (1-based) that other shards hold (`runs`, none of this shard's),
/// added to `rows`; false when they did not come (adaptive_shards.h, read_other_shards).
using OtherShardRows =
    std::function<bool(const std::vector<std::int64_t>& runs, int round, std::map<std::int64_t, RunRow>& rows)>;

/// The difficulties of terrains [first, last) of an adaptive plan (flat: 0), chosen from `earlier`,
/// the runs of the terrains before `first` (sim_error runs left out). Deterministic: a function of
/// the plan's config and `earlier` alone.
std::vector<double> choose_round(const BatchPlan& plan, const std::vector<RunRow>& earlier, int first, int last);

/// For a plan with chosen difficulties (has_chosen_difficulties), the ones its batch ran, from
/// DIR/terrains.csv (its `difficulty` column), so that replay and the report's strobe runs make the
/// terrains the batch ran. Nothing for a grid plan of levels. Throws UsageError naming the file when
/// it is missing or lacks a terrain.
void load_chosen_difficulties(BatchPlan& plan, const std::string& dir);

/// For a plan with batch.difficulties_from = DIR, the difficulties of DIR/terrains.csv, each terrain's
/// class checked against this plan's (the same seed, count and [terrain] classes make the same
/// terrains). Nothing without the key. Throws UsageError naming the file and the terrain.
void load_design_difficulties(BatchPlan& plan);

/// Runs an adaptive batch round by round. Before each round: the rows of the earlier rounds are read
/// from the journal (this shard's runs) and through `other_rows` (the other shards' runs), the
/// round's difficulties chosen and set in `plan`, then `run` runs the round's runs of `shard` that the
/// journal does not hold (a resumed batch makes the same choices, so it continues the same
/// sequence; every shard makes the same choices as the unsharded batch). A record whose difficulty
/// is not the chosen one is a RuntimeFailure. Stops after a round with a run missing (a stop
/// signal) or when `other_rows` fails: returns false; true when every round is done.
/// `choice_cpu_s` receives the CPU seconds spent reading the rows and choosing (this thread's).
bool run_rounds(BatchPlan& plan, const Journal& journal, const Shard& shard, const OtherShardRows& other_rows,
                const std::function<void(const BatchPlan&, const std::vector<std::int64_t>&)>& run,
                double& choice_cpu_s);

/// The runs of a batch: run(plan, todo) for a grid plan, run_rounds for an adaptive one (which
/// chooses its own runs round by round). Returns the adaptive choice's CPU seconds (grid: 0).
double run_plan(BatchPlan& plan, const std::vector<std::int64_t>& todo, const Journal& journal, const Shard& shard,
                const OtherShardRows& other_rows,
                const std::function<void(const BatchPlan&, const std::vector<std::int64_t>&)>& run);

}  // namespace hop
