// tune.h: `hopbench tune` — each foot at its own tuning (docs/tuning.md). Every evaluation is an
// ordinary batch of the training terrains (batch layer: plan, runner, journal); the search is
// NLopt's or CMA-ES's (tune/optimizer.h), a round of candidates run together.
#pragma once

#include <string>
#include <vector>

#include "batch/batch.h"
#include "eval/rows.h"
#include "tune/evaluation.h"
#include "tune/optimizer.h"

namespace hop {

struct TuneOptions {
  std::string out_dir = "hopbench-tune";
  int threads = 0;  ///< 0 = batch.threads, and 0 there = all cores
  bool resume = false;
  bool force = false;
  std::string command_line;
};

/// One evaluation of tune.csv.
struct TuneRow {
  std::string foot;
  int round = 0;      ///< the round's number for its foot, from 1 (NLopt: one candidate a round)
  int candidate = 0;  ///< its place in the round, from 0
  std::vector<double> values;  ///< one per parameter of the foot
  Score score;
};

/// An evaluation that shared the best objective, run again on the tie-break terrains.
struct TiebreakRow {
  std::size_t evaluation = 0;  ///< index into FootTune::rows
  Score score;                 ///< on the tie-break terrains
};

/// What one foot's tune found.
struct FootTune {
  std::string foot;
  std::vector<TuneParameter> params;
  std::vector<TuneRow> rows;
  std::size_t best = 0;         ///< index into rows: the first best, or the tie-break's pick
  /// each distinct candidate that shares the best objective, when the tie-break ran them again
  std::vector<TiebreakRow> tiebreak;
  std::string stop;             ///< why the search ended
  std::vector<std::string> warnings;  ///< best values within 2 % of a bound; a best shared by several
  ComparisonRow held_out;       ///< default (a) against tuned (b) on the held-out terrains
  Score held_out_default, held_out_tuned;
};

/// tune.csv: foot, round, candidate, each key of tune.parameters (empty where not tuned for the
/// foot), objective, falls, sim_errors, runs, distance_m, distance_share.
std::string tune_csv(const Config& cfg, const std::vector<FootTune>& feet);

/// A best value within 2 % of its box (in the search's unit coordinate) from a bound: a warning.
std::vector<std::string> bound_warnings(const std::string& foot, const std::vector<TuneParameter>& params,
                                        const std::vector<double>& values);

/// Several evaluations sharing the best objective: the training terrains cannot tell them apart and
/// the first is kept (docs/tuning.md, "Mechanism tuned too"). A warning that says how many, or "" when
/// the best is the only one.
std::string tie_warning(const std::string& foot, const std::vector<TuneRow>& rows, std::size_t best);

/// The tie-break (src/tune/tiebreak.cpp, docs/tuning.md "The tie-break"): the evaluations, as indices
/// into `rows` in their order, whose objective is exactly rows[best]'s.
std::vector<std::size_t> tied_evaluations(const std::vector<TuneRow>& rows, std::size_t best);
/// The one kept: the lowest objective on the tie-break terrains, the earliest evaluation of equals.
std::size_t tiebreak_pick(const std::vector<TiebreakRow>& rows);
/// What the tie-break did, as a warning: how many evaluations shared the best (`tied`; t.tiebreak
/// holds each distinct candidate of them once), the terrains, the one kept and the first (what the
/// tune kept without it).
std::string tiebreak_warning(const FootTune& t, std::size_t tied, int terrains, std::uint64_t seed);
/// tiebreak.csv: foot, evaluation (from 1, tune.csv's order per foot), objective, falls, sim_errors,
/// runs, distance_m, distance_share (on the tie-break terrains), kept (1 for the one kept).
std::string tiebreak_csv(const std::vector<FootTune>& feet);

/// Refuses (UsageError, before anything is written) a config the tuner cannot tune: more than the
/// one plain variant, held-out terrains seeded like the training ones, a foot without parameters,
/// or terrains a batch would refuse.
void check_tune_config(const Config& cfg);

/// Scores a round of candidates' values, in their order; `first` is the evaluation number (from 1)
/// of the round's first candidate.
using RoundEvaluator = std::function<std::vector<Score>(const std::vector<std::vector<double>>& candidates, int first)>;

/// Scores candidates' values on the tie-break terrains; `evaluations` are their numbers (from 1).
using TiebreakEvaluator = std::function<std::vector<Score>(const std::vector<std::vector<double>>& candidates,
                                                           const std::vector<int>& evaluations)>;

/// Tunes one foot; `evaluate` scores a round (run_tune: a batch per candidate, run together). With
/// `tiebreak`, evaluations that share the best objective are scored by it and its pick is kept.
FootTune tune_foot(const Config& cfg, const std::string& foot, const RoundEvaluator& evaluate,
                   const TiebreakEvaluator& tiebreak = nullptr);

/// `hopbench tune`. Returns the exit status (0, 128 + signal when stopped: resume with --resume).
int run_tune(const Config& cfg, const TuneOptions& opt);

}  // namespace hop
