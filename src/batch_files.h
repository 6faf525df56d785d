// batch_files.h: pieces of a batch directory shared by run, merge, report and replay.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch.h"
#include "eval/rows.h"

namespace hop {

/// Writes terrains.csv and terrains/T*.csv (when `write`); returns the terrain-set hash, a hash
/// of every terrain file's bytes and of terrains.csv, as manifest.json records it.
std::string write_terrains(const BatchPlan& plan, const std::string& dir, bool write);
/// The keys every manifest.json starts with: version, commit, hashes, seed, threads, shard.
nlohmann::ordered_json manifest_head(const Config& cfg, const std::string& config_hash,
                                     const std::string& terrain_set_hash, const nlohmann::json& threads,
                                     const std::string& shard);
/// summary.csv and comparisons.csv from DIR/runs.csv; `alpha` for the comparisons' verdicts.
/// Returns the rows of runs.csv it read.
std::vector<RunRow> write_summaries(const std::string& dir, double alpha);

}  // namespace hop
