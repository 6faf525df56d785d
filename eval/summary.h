// summary.h: per-batch statistics from run rows only (never samples): summary.csv, comparisons.csv.
#pragma once

#include <string>
#include <vector>

#include "rows.h"

namespace hop {

/// One row per (foot, variant, terrain class), plus terrain class "all" per (foot, variant);
/// sorted by foot, variant, then class with "all" last. Falls = outcome fell or stalled;
/// sim_error runs count in `runs` and `sim_errors` only (docs/evaluation.md).
std::vector<SummaryRow> summarize(const std::vector<RunRow>& runs);

/// Above this many (foot, variant) labels, compare_pairs compares fewer pairs than all.
constexpr int kAllPairsMaxLabels = 32;

/// Pairs of (foot, variant) labels a < b, per terrain class and "all", paired by terrain; McNemar
/// exact p, Holm-adjusted across the pairs within each class; verdict at alpha. The pairs: every
/// pair of labels while there are at most kAllPairsMaxLabels (496 pairs); beyond, each variant
/// against the reference variant (the first, in config order) with the same foot, and the feet
/// against each other within each variant — linear in the variants, not quadratic
/// (docs/evaluation.md). Sorted by (a, b, class with "all" last).
std::vector<ComparisonRow> compare_pairs(const std::vector<RunRow>& runs, double alpha);

/// "FOOT/VARIANT", e.g. "C/base".
std::string run_label(const std::string& foot, const std::string& variant);

/// True when the run counts as a fall (is_fall of its outcome, eval/record.h).
bool is_fall(const RunRow& r);
/// True when the run ended in sim_error.
bool is_sim_error(const RunRow& r);

/// Class order of the outputs: alphabetical, "all" last.
bool class_order(const std::string& a, const std::string& b);

}  // namespace hop
