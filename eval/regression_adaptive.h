// regression_adaptive.h: `hopbench compare` of batches whose terrains differ — adaptive batches
// whose results differ choose other difficulties: the fall rates are compared on the terrains both
// ran alike (paired), the d50 from the two posteriors (unpaired).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "boundary.h"
#include "regression.h"

namespace hop {

/// The note of every unpaired d50 row (boundary_regression.csv).
extern const std::string kUnpairedNote;

/// The terrains (index) that both batches ran alike: in both, and every run of the terrain of the
/// same class and difficulty in both. Throws NotComparable when the batches' (foot, variant) designs
/// differ, or a batch holds a run twice.
std::set<int> agreeing_terrains(const std::vector<RunRow>& baseline, const std::vector<RunRow>& candidate);

/// The runs of `runs` on the terrains in `terrains`, in their order.
std::vector<RunRow> runs_on_terrains(const std::vector<RunRow>& runs, const std::set<int>& terrains);

/// The d50 verdicts of two batches without pairing by terrain. Per (foot, variant, class): each
/// batch's posterior over (d50, slope, lapse) from all its runs (psi_posterior on the default grid,
/// sim_error runs left out); base_d50, cand_d50 their posterior medians (as in boundaries.csv), diff
/// their difference, and [diff_low, diff_high] the central `ci_level` interval of the posterior of
/// cand − base (the two d50 marginals independent, each value's mass spread over its cell). Its
/// posterior tail p = 2 min(P(cand − base < 0), P(> 0)) is Holm-adjusted across every row of the
/// batch with a tail, all classes one family (`p_holm`: a batch is a regression when any row is, so
/// its false alarms stay at alpha); verdict regression when diff < −margin_d and p_holm < alpha,
/// improvement when diff > margin_d and p_holm < alpha, else no_difference; empty when a side has
/// no d50 (note base_… / cand_…, as compare_boundaries). `pairs`: the class's terrains in `agree`
/// where neither run is a sim_error. Every row's note holds kUnpairedNote.
BoundaryRegressionReport compare_boundaries_unpaired(const std::vector<RunRow>& baseline,
                                                     const std::vector<RunRow>& candidate, const std::set<int>& agree,
                                                     double margin_d, double alpha);

/// How `hopbench compare` reads two batches (src/batch/compare.cpp picks it from their config.toml).
enum class CompareReading {
  logistic,   ///< two grid batches: fall rates paired over the terrain set, d50 by the logistic fits' bootstrap
  posterior,  ///< a grid batch read by the posterior: fall rates paired over the terrain set, d50 unpaired
  adaptive,   ///< an adaptive batch: fall rates paired over the agreeing terrains only, d50 unpaired
};

/// compare's two verdicts: the fall rates and the d50.
struct BatchComparison {
  RegressionReport rates;
  BoundaryRegressionReport d50;
  std::set<int> agree;  ///< agreeing_terrains (the adaptive and posterior readings; empty for the logistic one)
  bool regression() const { return rates.regression || d50.regression; }  ///< compare's exit status 1
};

/// compare's rules on two batches' runs, read as `reading` (the terrains paired: agreeing_terrains);
/// `bp` is the logistic reading's bootstrap. Throws NotComparable as the functions it calls.
BatchComparison compare_runs(const std::vector<RunRow>& baseline, const std::vector<RunRow>& candidate,
                             CompareReading reading, double alpha, double margin, double margin_d,
                             const BoundaryParams& bp = {});

}  // namespace hop
