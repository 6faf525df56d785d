// subsets_command.h: `hopbench subsets DIR` — the subset statistics of a finished batch (subsets.csv).
#pragma once

#include <string>

#include "eval/subsets.h"

namespace hop {

/// The rows, runs, strides, events and terrain profiles of the finished batch in `dir`, as the subset
/// statistics read them. Throws UsageError naming the file for an unfinished batch, a missing or
/// malformed file, or a run whose terrain has no profile in terrains/.
SubsetInput read_subset_input(const std::string& dir);

/// subsets.csv of the batch in `dir` (header and rows). Throws UsageError as read_subset_input.
std::string subsets_csv(const std::string& dir);

/// `hopbench subsets DIR [--out FILE]`: writes subsets.csv (DIR/subsets.csv unless `out_file`) whole,
/// and prints where. Exit 0; bad input is a UsageError (exit 2) and nothing is written.
int subsets_command(const std::string& dir, const std::string& out_file);

}  // namespace hop
