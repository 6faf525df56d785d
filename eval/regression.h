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

}  // namespace hop
