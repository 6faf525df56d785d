// batch_files.h: pieces of a batch directory shared by run, merge, report, replay and terrain.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch/batch.h"
#include "eval/rows.h"
#include "report/report_html.h"
#include "util/hash.h"

namespace hop {

/// The terrain-set hash (manifest.json terrain_set_hash): FNV-1a from `basis` over each terrain's
/// segment file and obstacle file (the header alone when it has none) in index order, then
/// terrains.csv without its source column.
class TerrainSetHash {
 public:
  explicit TerrainSetHash(std::uint64_t basis = kFnvOffset) : h_(basis) {}
  void add(const std::string& segments_csv, const std::string& obstacles_csv);
  std::string finish(const std::string& terrains_csv_without_source);

 private:
  std::uint64_t h_;
};

/// The project's one terrain-set writer: terrains.csv and terrains/T*.csv (+ .obstacles.csv, and
/// .svg pictures with `svg`) of terrain(0) .. terrain(count - 1), when `write`; `sources[i]` is the
/// file terrain i was read from (terrains.csv source; none for generated terrains). Returns the
/// terrain-set hash, a hash of every terrain file's bytes and of terrains.csv without its source
/// column, as manifest.json records it.
std::string write_terrains(const std::function<Terrain(int)>& terrain, int count, const std::string& dir,
                           bool write, bool svg = false, const std::vector<std::string>& sources = {});
/// The same for the terrains of a plan; `stop` is asked before each terrain, and when it says so
/// the writing ends with TerrainsStopped (the files written so far are whole, terrains.csv is not).
struct TerrainsStopped {};
std::string write_terrains(const BatchPlan& plan, const std::string& dir, bool write,
                           const std::function<bool()>& stop = {});
/// The hash scheme of manifest.json's and the journal's hashes: 2 = standard FNV-1a (kFnvOffset);
/// 1 (a manifest without "hash_scheme") = the older basis kSeedBasis.
constexpr int kHashScheme = 2;
/// The keys every manifest.json starts with: version, commit, hash_scheme, hashes, seed, threads,
/// shard, and csv_schema (file -> layout version, docs/schema.md).
nlohmann::ordered_json manifest_head(const Config& cfg, const std::string& config_hash,
                                     const std::string& terrain_set_hash, const nlohmann::json& threads,
                                     const std::string& shard);
/// summary.csv, comparisons.csv, boundaries.csv and boundary_comparisons.csv from DIR/runs.csv;
/// eval.alpha for the comparisons' verdicts, batch.boundary_fit (and batch.sampler) for the boundaries' method.
/// Returns the rows of runs.csv it read.
std::vector<RunRow> write_summaries(const std::string& dir, const Config& cfg);
/// DIR/manifest.json, checked for the keys every batch has. Throws UsageError.
nlohmann::json read_manifest(const std::string& dir);
/// DIR/config.toml. Throws UsageError.
Config load_dir_config(const std::string& dir);
/// The text of a batch's config.toml: the resolved config, every key with its comment.
std::string batch_config_toml(const Config& cfg);
/// Re-simulates the runs of pick_strobe_runs(runs, opt.strobe_runs) exactly as the batch did
/// (DIR/config.toml) and draws each over its window. A run that cannot be re-simulated gets a note.
std::vector<StrobePicture> strobe_pictures(const std::string& dir, const std::vector<RunRow>& runs,
                                           const ReportOptions& opt);
/// Re-simulates a few sample runs of DIR (falls first) as the batch ran them and writes
/// DIR/report.html with their strobe pictures (batch/strobes.cpp).
void write_report(const std::string& dir);

}  // namespace hop
