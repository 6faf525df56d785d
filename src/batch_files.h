// batch_files.h: pieces of a batch directory shared by run, merge, report and replay.
#pragma once

#include <string>

#include "batch.h"

namespace hop {

/// Writes terrains.csv and terrains/T*.csv (when `write`); returns the terrain-set hash, a hash
/// of every terrain file's bytes and of terrains.csv, as manifest.json records it.
std::string write_terrains(const BatchPlan& plan, const std::string& dir, bool write);
/// summary.csv and comparisons.csv from DIR/runs.csv; `alpha` for the comparisons' verdicts.
void write_summaries(const std::string& dir, double alpha);

}  // namespace hop
