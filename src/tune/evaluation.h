// evaluation.h: one candidate of a tune as an ordinary batch — its config, its score from runs.csv,
// and its batch folder run (or resumed, or read back when it is complete).
#pragma once

#include <string>
#include <vector>

#include "batch/batch.h"
#include "config/tune_keys.h"
#include "eval/rows.h"

namespace hop {

/// A candidate's score over its runs (docs/tuning.md, "The objective").
struct Score {
  int runs = 0;
  int falls = 0;       ///< fell or stalled
  int sim_errors = 0;  ///< counted as failures by the objective, so that no candidate gains by them
  double distance_m = 0;      ///< mean distance of the runs, m
  double distance_share = 0;  ///< mean of each run's distance / (desired_speed * duration), in [0, 1]
  double objective = 0;       ///< (falls + sim_errors) / runs + distance_weight * (1 - distance_share)
};

/// The score of a batch's rows under `cfg` (its controller.desired_speed, batch.duration_s and
/// tune.distance_weight).
Score score_runs(const std::vector<RunRow>& rows, const Config& cfg);

/// The tuned config of `foot`: `base` with each parameter's value set (in its section, not as a
/// variant) and batch.feet = {foot}. `hopbench run` takes it as it is.
Config tuned_config(const Config& base, const std::string& foot, const std::vector<TuneParameter>& params,
                    const std::vector<double>& values);
/// The batch of one candidate: the training terrains of training_terrain_config, the one foot, one
/// variant "candidate" holding the values as overrides.
Config candidate_config(const Config& base, const std::string& foot, const std::vector<TuneParameter>& params,
                        const std::vector<double>& values);
/// The held-out batch of a foot: tune.validation_terrains from tune.validation_seed, variants
/// "default" (the config as given) and "tuned" (the values as overrides).
Config validation_config(const Config& base, const std::string& foot, const std::vector<TuneParameter>& params,
                         const std::vector<double>& values);

/// The tie-break batch of a candidate (docs/tuning.md, "The tie-break"): tune.tiebreak_terrains
/// from tune.tiebreak_seed, one variant "candidate" holding the values, as candidate_config's.
Config tiebreak_config(const Config& base, const std::string& foot, const std::vector<TuneParameter>& params,
                       const std::vector<double>& values);

/// Runs the batch `cfg` into `dir` as part of a tune (no report.html, no closing lines): a complete
/// batch there of the same config is read back, an unfinished one is resumed, anything else in `dir`
/// is replaced. Returns its runs.csv rows; throws UsageError when the batch there has another
/// config, and StopRequested (with the exit status) when run_batch stopped early.
std::vector<RunRow> run_part(const Config& cfg, const std::string& dir, int threads, bool write_report = false);

/// run_part ended before its batch was complete: a stop signal (128 + signal) or failure (3).
struct StopRequested {
  int status;
};

}  // namespace hop
