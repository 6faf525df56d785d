// psi.h: the Bayesian failure boundary — a posterior over (d50, slope, lapse) on a fixed grid, its
// summaries (posterior median d50 with a 95 % credible interval), and the Psi choice of the next
// difficulties (Kontsevich & Tyler 1999), with the lapse rate as a nuisance parameter (Prins 2013).
//
// The model of one design (foot, variant) on one terrain class:
//   P(fall | d) = lapse / 2 + (1 - lapse) / (1 + exp(-slope (d - d50)))
// A lapse is a run whose outcome ignores the difficulty: a fall or a safe run, each with lapse / 2,
// so P(fall | d50) = 1/2 whatever the lapse. The prior is uniform over the grid: d50 uniform, slope
// uniform in log, lapse uniform (docs/evaluation.md, "Adaptive sampling").
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "boundary.h"

namespace hop {

/// The grid of the posterior and the candidate difficulties (defaults documented in docs/evaluation.md).
struct PsiParams {
  double d50_low = -0.25;     ///< d50 grid: d50_points values from d50_low to d50_high
  double d50_high = 1.25;
  int d50_points = 121;       ///< step 0.0125
  double slope_low = 1.0;     ///< slope grid, logit per unit difficulty: log-spaced
  double slope_high = 256.0;
  int slope_points = 17;      ///< factor sqrt(2) between neighbours
  double lapse_high = 0.1;    ///< lapse grid: lapse_points values from 0 to lapse_high
  int lapse_points = 5;
  int candidates = 21;        ///< difficulties the choice may pick: 0, 1/20, ..., 1
  int max_branches = 16;      ///< outcome combinations of a round's pending picks kept (most probable)
  double ci_level = 0.95;     ///< credible interval: central, from the d50 marginal
  bool slope_of_interest = false;  ///< the entropy of (d50, slope) (Psi) or of d50 alone (slope a nuisance too)
};

/// The grid and the fall probability at each candidate difficulty for each grid point.
class PsiGrid {
 public:
  explicit PsiGrid(const PsiParams& p = {});
  const PsiParams& params() const { return p_; }
  std::size_t size() const { return d50_.size() * slope_.size() * lapse_.size(); }
  std::size_t groups() const { return d50_.size() * slope_.size(); }  ///< (d50, slope) cells
  std::size_t lapses() const { return lapse_.size(); }
  const std::vector<double>& d50_values() const { return d50_; }
  const std::vector<double>& slope_values() const { return slope_; }
  const std::vector<double>& lapse_values() const { return lapse_; }
  const std::vector<double>& candidates() const { return cand_; }
  /// Grid point index of (d50 i, slope j, lapse l); the lapse varies fastest.
  std::size_t index(std::size_t i, std::size_t j, std::size_t l) const {
    return (i * slope_.size() + j) * lapse_.size() + l;
  }
  /// P(fall | d) at every grid point.
  std::vector<double> fall_probabilities(double d) const;
  /// P(fall | candidate c) at every grid point (precomputed).
  const std::vector<double>& candidate_fall(std::size_t c) const { return cand_fall_[c]; }
  /// The candidate whose difficulty is exactly d, or -1.
  int candidate_of(double d) const;
  /// log P(fall | candidate c) and log P(no fall | candidate c) at every grid point (precomputed).
  const std::vector<double>& candidate_log_fall(std::size_t c) const { return cand_log_fall_[c]; }
  const std::vector<double>& candidate_log_safe(std::size_t c) const { return cand_log_safe_[c]; }

 private:
  PsiParams p_;
  std::vector<double> d50_, slope_, lapse_, cand_;
  std::vector<std::vector<double>> cand_fall_, cand_log_fall_, cand_log_safe_;
};

/// The posterior of one design: probabilities over the grid, normalised, from the uniform prior
/// and the trials (NaN difficulties dropped).
std::vector<double> psi_posterior(const PsiGrid& g, const std::vector<DoseLevel>& levels);

/// Summaries of a posterior: the posterior median d50 and the central credible interval of its
/// marginal (each grid value's mass spread evenly over its cell), the posterior median slope (in
/// log), the posterior mean lapse. An interval end in the first or last cell of the grid is NaN
/// (open: the data do not bound it within the grid).
struct PsiSummary {
  double d50 = std::numeric_limits<double>::quiet_NaN();
  double d50_low = std::numeric_limits<double>::quiet_NaN();
  double d50_high = std::numeric_limits<double>::quiet_NaN();
  double slope = std::numeric_limits<double>::quiet_NaN();
  double lapse = std::numeric_limits<double>::quiet_NaN();
};
PsiSummary summarize_posterior(const PsiGrid& g, const std::vector<double>& posterior);

/// The marginal of d50 on g.d50_values(): slope and lapse summed out.
std::vector<double> psi_d50_marginal(const PsiGrid& g, const std::vector<double>& posterior);

/// P(d50 of b > d50 of a) for two independent posteriors on the same grid, a tie (the same grid
/// value) counted half. The central L credible interval of d50_b - d50_a excludes 0 when this is
/// above (1 + L) / 2 or below (1 - L) / 2.
double psi_prob_greater(const PsiGrid& g, const std::vector<double>& a, const std::vector<double>& b);

/// The posterior of d50_b - d50_a for two independent posteriors on the same grid, from their d50
/// marginals (psi_d50_marginal; each value's mass spread evenly over its cell, the differences on
/// the grid of the d50 step): its central g.params().ci_level interval and its two-sided tail
/// 2 min(P(< 0), P(> 0)), the mass at 0 split evenly.
struct PsiDifference {
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
  double tail = std::numeric_limits<double>::quiet_NaN();
};
PsiDifference psi_difference(const PsiGrid& g, const std::vector<double>& marginal_a,
                             const std::vector<double>& marginal_b);

/// The boundaries.csv row of one group of trials by the posterior (method "psi", labels empty):
/// every group with two or more difficulties gets a d50 (one: no_spread); notes outside_range (median outside [0, 1]) and
/// open_interval as fit_boundary gives them, unknown_difficulty when no trial has a difficulty.
/// With `d50_marginal`, also the posterior's d50 marginal (psi_d50_marginal) when the row has a d50
/// (left empty otherwise), from the same posterior.
BoundaryRow psi_boundary(const PsiGrid& g, const std::vector<Trial>& trials, std::vector<double>* d50_marginal = nullptr);

/// compute_boundaries by the posterior: one row per (foot, variant, terrain class), method "psi".
std::vector<BoundaryRow> compute_psi_boundaries(const std::vector<RunRow>& runs, const PsiGrid& g);

/// The boundaries.csv rows of a batch: compute_psi_boundaries on the default grid when `posterior`
/// (batch.boundary_fit, posterior_boundaries of config.h), else compute_boundaries (the logistic fit).
std::vector<BoundaryRow> fitted_boundaries(const std::vector<RunRow>& runs, bool posterior);

/// boundary_comparisons.csv by the posterior (method psi): compare_d50's rows, d50_a and d50_b the
/// two labels' boundaries.csv d50 (psi_boundary of each label's usable runs of the class), diff
/// their difference, [diff_low, diff_high] psi_difference's interval (the two posteriors taken as
/// independent: note `unpaired`, as compare's unpaired rows); a label without a d50 gives its note
/// with prefix a_ / b_ and no difference. replicates 0.
std::vector<D50ComparisonRow> compare_psi_d50(const std::vector<RunRow>& runs, const PsiGrid& g);

/// The boundary_comparisons.csv rows of a batch, read as its boundaries.csv is (fitted_boundaries):
/// compare_psi_d50 on the default grid when `posterior`, else compare_d50 (the paired bootstrap).
std::vector<D50ComparisonRow> fitted_d50_comparisons(const std::vector<RunRow>& runs, bool posterior);

/// The Psi choice for one terrain class: the difficulties (from g.candidates()) of its next `count`
/// terrains, one for all designs. Each pick minimises the expected entropy of the (d50, slope)
/// marginal, lapse summed out, summed over the designs, expected over the outcomes of this pick and
/// of the earlier picks of the same call (their outcome combinations, the g.params().max_branches
/// most probable kept). Ties go to the lower difficulty. A pure function of its arguments.
std::vector<double> psi_choose(const PsiGrid& g, const std::vector<std::vector<double>>& posteriors, int count);

/// The expected entropy (nats) of candidate c for one posterior: the number psi_choose minimises.
double psi_expected_entropy(const PsiGrid& g, const std::vector<double>& posterior, std::size_t c);

}  // namespace hop
