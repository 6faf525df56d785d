// regression.h: `hopbench compare` — a candidate batch against a baseline, paired by terrain.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "evaluate.h"  // recompute_stride_metrics, for `hopbench report`
#include "rows.h"

namespace hop {

/// One (foot, variant) on one terrain class ("all" = every class), baseline vs candidate.
/// A failure here is outcome fell, stalled or sim_error (a candidate that breaks the simulation
/// must not pass the nightly).
struct RegressionRow {
  std::string foot;
  std::string variant;
  std::string terrain_class;
  int pairs = 0;             ///< terrains run by both batches
  int base_falls = 0;        ///< failures in the baseline
  int cand_falls = 0;        ///< failures in the candidate
  double base_fall_rate = 0;
  double cand_fall_rate = 0;
  int base_only_falls = 0;   ///< terrains where only the baseline failed (McNemar's b)
  int cand_only_falls = 0;   ///< terrains where only the candidate failed (McNemar's c)
  double p_exact = 1;        ///< McNemar exact, two-sided
  double p_holm = 1;         ///< Holm-adjusted across the (foot, variant) rows of this class
  std::string verdict;       ///< regression, improvement, no_difference
};

/// Every row, sorted by (foot, variant, class with "all" last). `regression` is true when an
/// "all" row says regression; per-class rows are for diagnosis (docs/evaluation.md).
struct RegressionReport {
  std::vector<RegressionRow> rows;
  bool regression = false;
};

/// The two batches do not hold the same (terrain, foot, variant) runs.
struct NotComparable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// `hopbench compare`'s default margin: the smallest fall-rate increase that counts as a regression.
constexpr double kDefaultRegressionMargin = 0.02;

/// Regression verdicts: p_holm < alpha and candidate fall rate - baseline fall rate >= margin
/// (improvement: the other way round). Throws NotComparable when the run sets differ (or hold a
/// run twice, or a terrain changes class).
RegressionReport compare_batches(const std::vector<RunRow>& baseline, const std::vector<RunRow>& candidate,
                                 double alpha, double margin);

std::string regression_csv_header();
std::string format_csv(const RegressionRow& r);
RegressionRow parse_regression_row(const std::string& line, const std::string& where);

/// Human-readable verdict table for stdout, ending with a line "REGRESSION" or "no regression".
std::string format_regression_table(const RegressionReport& r);

/// The most a comparison of two batches can see: the fewest candidate-only falls among `pairs`
/// terrains that McNemar's exact test, Holm-adjusted over `labels` (foot, variant) rows, flags at
/// `alpha`, and the fall-rate rise that makes (at least `margin`). Every discordant terrain going
/// one way is the most favourable case, so no smaller change is ever flagged. `falls` is 0 when no
/// change can be flagged at all (too few terrains).
struct DetectableRise {
  int falls = 0;
  double rise = 1;
};
DetectableRise smallest_flaggable_rise(int pairs, int labels, double alpha, double margin);
/// One line for the user: what `compare` can flag between batches of this size, and a warning when
/// that is coarser than `useful_rise` (a rise of 0.25: a quarter of the runs more falling).
std::string describe_detectable_rise(int pairs, int labels, double alpha, double margin);

}  // namespace hop
