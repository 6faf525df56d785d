// report_tune.h: the page of a tune (DIR/report.html of `hopbench tune`): per foot the objective
// against evaluations, each parameter's path, the best values and the held-out comparison.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "eval/rows.h"

namespace hop {

/// What the page shows of one foot's tune (plain data: the report never runs anything).
struct TuneReportFoot {
  std::string foot;
  std::vector<std::string> keys;           ///< the tuned keys
  std::vector<double> objective;           ///< per evaluation
  std::vector<std::vector<double>> units;  ///< per evaluation, each value in its box (0 = lower bound, 1 = upper)
  std::size_t best = 0;                    ///< the best evaluation (index)
  std::vector<double> best_values;         ///< per key
  ComparisonRow held_out;                  ///< a = FOOT/default, b = FOOT/tuned
  int default_failures = 0, tuned_failures = 0, held_out_runs = 0;
  std::vector<std::string> warnings;       ///< best values at a bound; a best shared by several
};

/// The tune's section of a page: per foot, two charts and two tables.
std::string tune_section_html(const std::vector<TuneReportFoot>& feet, const std::string& optimizer, int budget);
/// The whole page: deterministic, self-contained (inline SVG and CSS).
std::string tune_report_html(const std::vector<TuneReportFoot>& feet, const std::string& optimizer, int budget);

}  // namespace hop
