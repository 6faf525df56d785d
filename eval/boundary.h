// boundary.h: failure boundaries — logistic fits of fall probability against terrain difficulty.
//
// Per (foot, variant, terrain class): P(fall | d) = 1 / (1 + exp(-(b0 + b1 d))) fitted by IRLS on
// runs aggregated into one binomial count per distinct difficulty; the boundary d50 = -b0 / b1 with
// a 95 % profile-likelihood interval; paired bootstraps over terrains for the d50 difference of two
// designs and for `hopbench compare`. Degenerate cases give NaN and a note, never a made-up number
// (docs/evaluation.md, "Failure boundaries").
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "rows.h"

namespace hop {

/// Settings of the fits, intervals and bootstraps (defaults documented in docs/evaluation.md).
struct BoundaryParams {
  int min_runs = 10;                  ///< fewer runs in a fit: note too_few_runs
  double search_low = -1.0;           ///< profile search range of d50 (difficulty units); an interval
  double search_high = 2.0;           ///< end beyond it is open (note open_interval)
  double profile_chi2 = 3.841458820694124;  ///< deviance rise at the interval ends (chi2(1) 95 %)
  int replicates = 1000;              ///< bootstrap replicates B
  double ci_level = 0.95;             ///< level of the bootstrap percentile intervals
  double max_dropped_share = 0.05;    ///< more degenerate replicates than this: empty interval
  std::uint64_t seed = 20260101;      ///< base seed; each row mixes in its labels and class
};

/// Runs at one difficulty: n runs (bootstrap: summed multiplicities), k of them falls.
struct DoseLevel {
  double d = 0;
  double n = 0;
  double k = 0;
};

/// One run as the fits see it: its difficulty (NaN unknown) and whether it fell.
struct Trial {
  double difficulty = std::numeric_limits<double>::quiet_NaN();
  bool fall = false;
};

/// Aggregates trials into levels sorted by d, one O(n) pass (hashing d); NaN difficulties are dropped.
std::vector<DoseLevel> aggregate_levels(const std::vector<Trial>& trials);

/// A logistic fit logit P(fall) = b0 + b1 d.
struct LogisticFit {
  double b0 = std::numeric_limits<double>::quiet_NaN();
  double b1 = std::numeric_limits<double>::quiet_NaN();   ///< slope, logit per unit difficulty
  double d50 = std::numeric_limits<double>::quiet_NaN();  ///< -b0 / b1; NaN when degenerate or b1 <= 0
  double loglik = std::numeric_limits<double>::quiet_NaN();  ///< log-likelihood at (b0, b1)
  double runs = 0;        ///< sum of n over the levels
  double falls = 0;       ///< sum of k
  int iterations = 0;     ///< Newton steps taken
  bool converged = false;
  /// "" or one of no_falls, all_falls, no_spread, too_few_runs, separation, not_converged (b0, b1
  /// NaN), not_increasing (b0, b1 kept, d50 NaN).
  std::string note;
};

/// IRLS (Newton on the 2x2 normal equations, with step halving) from b = (logit of the fall share,
/// 0); O(levels) per iteration, 5-8 iterations. Degenerate data (separation included) are detected
/// before fitting and give their note.
LogisticFit fit_logistic(const std::vector<DoseLevel>& levels, const BoundaryParams& p = {});

/// Profile deviance of d50 = theta: 2 (loglik of the fit - max over s of the log-likelihood of
/// logit p = s (d - theta)). 0 at the fitted d50; `s` is the start of the 1-D Newton search and
/// receives its maximiser.
double d50_profile_deviance(const std::vector<DoseLevel>& levels, const LogisticFit& fit, double theta,
                            double& s);

/// Profile-likelihood interval of d50: the d50 values, nearest the fit on each side, where the
/// profile deviance reaches p.profile_chi2; NaN (open) when it does not within
/// [p.search_low, p.search_high]. Both NaN when the fit has no d50.
struct D50Interval {
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
};
D50Interval d50_profile_interval(const std::vector<DoseLevel>& levels, const LogisticFit& fit,
                                 const BoundaryParams& p = {});

/// boundaries.csv: the failure boundary of one (foot, variant, terrain class).
struct BoundaryRow {
  std::string foot;
  std::string variant;
  std::string terrain_class;
  int runs = 0;       ///< runs in the fit: not sim_error, with a known difficulty
  int falls = 0;      ///< falls among them
  double d50 = std::numeric_limits<double>::quiet_NaN();       ///< difficulty of a 50 % fall chance
  double d50_low = std::numeric_limits<double>::quiet_NaN();   ///< profile-likelihood 95 %
  double d50_high = std::numeric_limits<double>::quiet_NaN();
  double slope = std::numeric_limits<double>::quiet_NaN();     ///< b1, logit per unit difficulty
  std::string note;   ///< "" or notes joined by ';' (docs/evaluation.md)
  double lapse = std::numeric_limits<double>::quiet_NaN();     ///< psi: posterior mean lapse rate
  std::string method = "logistic";  ///< logistic (profile interval) or psi (posterior, credible interval)
};

/// The fit, interval and notes of one group of trials (labels left empty). sim_error runs must
/// already be left out; trials with a NaN difficulty are dropped (none left: unknown_difficulty).
BoundaryRow fit_boundary(const std::vector<Trial>& trials, const BoundaryParams& p = {});

/// One row per (foot, variant, terrain class), sorted by foot, variant, class (class_order). The
/// class "file" and classes where no run has a difficulty are skipped; sim_error runs left out.
std::vector<BoundaryRow> compute_boundaries(const std::vector<RunRow>& runs, const BoundaryParams& p = {});

/// compute_boundaries with another fit of each group's trials (sim_error runs already left out).
std::vector<BoundaryRow> compute_boundaries_by(const std::vector<RunRow>& runs,
                                               const std::function<BoundaryRow(const std::vector<Trial>&)>& fit);

/// boundary_comparisons.csv: d50 of label b minus d50 of label a on the same terrains of one class.
struct D50ComparisonRow {
  std::string a;              ///< label FOOT/VARIANT, a < b
  std::string b;
  std::string terrain_class;
  int terrains = 0;           ///< terrains where both have a run (not sim_error, known difficulty)
  double d50_a = std::numeric_limits<double>::quiet_NaN();
  double d50_b = std::numeric_limits<double>::quiet_NaN();
  double diff = std::numeric_limits<double>::quiet_NaN();       ///< d50_b - d50_a
  double diff_low = std::numeric_limits<double>::quiet_NaN();   ///< paired bootstrap, percentile 95 %
  double diff_high = std::numeric_limits<double>::quiet_NaN();
  int replicates = 0;         ///< bootstrap replicates kept (both fits usable); 0 for method psi
  std::string note;           ///< "" or notes joined by ';'
  std::string method = "logistic";  ///< logistic (the paired bootstrap) or psi (the two posteriors, psi.h)
};

/// Paired bootstrap of d50_b - d50_a per class, for pairs of labels with the same variant (feet
/// compared) or the same foot (variants compared); beyond kAllPairsMaxLabels labels (summary.h) a
/// foot's variants only against the reference variant (the first run's). Deterministic: a per-row seed from p.seed, the
/// labels and the class; independent of the order of `runs`. Throws std::invalid_argument when a
/// (terrain, foot, variant) occurs twice. Sorted by (a, b, class).
std::vector<D50ComparisonRow> compare_d50(const std::vector<RunRow>& runs, const BoundaryParams& p = {});

/// One label's usable trials (not sim_error, known difficulty) in one class, by terrain index.
using TrialsByTerrain = std::map<int, Trial>;
/// Fills a row's d50_a … note from the two labels' trials of its class (row.a, b, class, terrains set).
using D50PairFit = std::function<void(D50ComparisonRow& row, const TrialsByTerrain& a, const TrialsByTerrain& b)>;

/// compare_d50's rows (the same pairs of labels, classes, order and `terrains`), each filled by `fit`.
std::vector<D50ComparisonRow> compare_d50_by(const std::vector<RunRow>& runs, const D50PairFit& fit);

/// boundary_regression.csv: one (foot, variant, class) of a candidate batch against a baseline.
struct BoundaryRegressionRow {
  std::string foot;
  std::string variant;
  std::string terrain_class;
  int pairs = 0;              ///< terrains where neither run is sim_error
  double base_d50 = std::numeric_limits<double>::quiet_NaN();
  double cand_d50 = std::numeric_limits<double>::quiet_NaN();
  double diff = std::numeric_limits<double>::quiet_NaN();       ///< cand_d50 - base_d50
  double diff_low = std::numeric_limits<double>::quiet_NaN();   ///< paired bootstrap, percentile 95 %
  double diff_high = std::numeric_limits<double>::quiet_NaN();
  std::string verdict;        ///< regression, improvement, no_difference; "" when degenerate
  std::string note;
  /// unpaired rows (compare_boundaries_unpaired): the Holm-adjusted posterior tail that decides the
  /// verdict; NaN (an empty cell) for the paired bootstrap's rows, decided by their interval
  double p_holm = std::numeric_limits<double>::quiet_NaN();
};

struct BoundaryRegressionReport {
  std::vector<BoundaryRegressionRow> rows;  ///< sorted by foot, variant, class
  bool regression = false;                  ///< some row says regression
};

/// d50 of candidate vs baseline, paired by terrain. Verdict regression when diff < -margin_d and
/// the interval's upper end < 0 (the boundary moved to easier terrain); improvement when
/// diff > margin_d and the lower end > 0. Throws NotComparable (regression.h) unless both batches
/// hold the same terrains (index, class, difficulty) and the same (terrain, foot, variant) runs.
BoundaryRegressionReport compare_boundaries(const std::vector<RunRow>& baseline,
                                            const std::vector<RunRow>& candidate, double margin_d,
                                            const BoundaryParams& p = {});

/// The notes a fit gives instead of a number (docs/evaluation.md); a comparison's cells carry them
/// with the side as a prefix (a_, b_, base_, cand_).
extern const std::vector<std::string> kFitNotes;
/// The note of a paired interval with too many bootstrap replicates dropped.
extern const std::string kBootstrapNote;

// --- CSV (eval/csv_boundary.cpp; 4 decimals for every d50, interval end, difference and slope) ---
std::string boundaries_csv_header();
std::string format_csv(const BoundaryRow& r);
BoundaryRow parse_boundary_row(const std::string& line, const std::string& where);
std::vector<BoundaryRow> read_boundaries_csv(const std::string& path);

std::string boundary_comparisons_csv_header();
std::string format_csv(const D50ComparisonRow& r);
D50ComparisonRow parse_d50_comparison_row(const std::string& line, const std::string& where);
std::vector<D50ComparisonRow> read_boundary_comparisons_csv(const std::string& path);

std::string boundary_regression_csv_header();
std::string format_csv(const BoundaryRegressionRow& r);
BoundaryRegressionRow parse_boundary_regression_row(const std::string& line, const std::string& where);
std::vector<BoundaryRegressionRow> read_boundary_regression_csv(const std::string& path);

/// Human-readable table for stdout, ending with "d50 REGRESSION" or "no d50 regression".
std::string format_boundary_regression_table(const BoundaryRegressionReport& r);

}  // namespace hop
