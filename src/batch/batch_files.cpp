// batch_files.cpp: the terrain-set writer, manifest keys, summaries and reading a batch directory.
#include "batch/batch_files.h"

#include <sstream>

#include "eval/boundary.h"
#include "eval/psi.h"
#include "eval/csv.h"
#include "eval/schema.h"
#include "eval/summary.h"
#include "terrain/svg.h"
#include "terrain/terrain_io.h"
#include "util/files.h"
#include "util/hash.h"
#include "version.h"

namespace hop {

void TerrainSetHash::add(const std::string& segments_csv, const std::string& obstacles_csv) {
  h_ = fnv1a(segments_csv, h_);
  h_ = fnv1a(obstacles_csv, h_);
}

std::string TerrainSetHash::finish(const std::string& terrains_csv_without_source) {
  return hex64(fnv1a(terrains_csv_without_source, h_));
}

std::string write_terrains(const std::function<Terrain(int)>& terrain, int count, const std::string& dir,
                           bool write, bool svg, const std::vector<std::string>& sources) {
  TerrainSetHash h;
  std::string table = terrains_csv_header();
  // the hash covers terrains.csv without its source column: the same terrains read from another
  // path, and a terrain set hashed before the column existed (schema 2), keep their hash
  std::string hashed = terrains_csv_without_source(table);
  if (write) make_dirs(dir + "/terrains");
  for (int i = 0; i < count; ++i) {
    Terrain t = terrain(i);
    std::ostringstream seg, obs;
    write_segments_csv(t, seg);
    write_obstacles_csv(t, obs);
    h.add(seg.str(), obs.str());
    const std::string row =
        terrains_csv_row(t, static_cast<std::size_t>(i) < sources.size() ? sources[static_cast<std::size_t>(i)] : "");
    table += row;
    hashed += terrains_csv_without_source(row);
    if (write) {
      std::string name = terrain_file_name(i);
      std::string base = dir + "/terrains/" + name.substr(0, name.size() - 4);
      write_file_atomic(base + ".csv", seg.str());
      if (!t.obstacles.empty()) write_file_atomic(base + ".obstacles.csv", obs.str());
      if (svg) write_file_atomic(base + ".svg", terrain_svg(t));
    }
  }
  if (write) write_file_atomic(dir + "/terrains.csv", table);
  return h.finish(hashed);
}

std::string write_terrains(const BatchPlan& plan, const std::string& dir, bool write,
                           const std::function<bool()>& stop) {
  // terrains read with --terrain-file keep their file's name (terrains.csv source)
  const std::vector<std::string> none;
  auto terrain = [&plan, &stop](int i) {
    if (stop && stop()) throw TerrainsStopped{};
    return plan.terrain(i);
  };
  return write_terrains(terrain, plan.terrain_count, dir, write, false,
                        plan.from_files ? plan.config.batch.terrain_files : none);
}

nlohmann::ordered_json manifest_head(const Config& cfg, const std::string& config_hash,
                                     const std::string& terrain_set_hash, const nlohmann::json& threads,
                                     const std::string& shard) {
  nlohmann::ordered_json m;
  m["version"] = HOPBENCH_VERSION;
  m["git_commit"] = HOPBENCH_GIT_COMMIT;
  m["hash_scheme"] = kHashScheme;
  m["config_hash"] = config_hash;
  m["terrain_set_hash"] = terrain_set_hash;
  m["seed"] = cfg.batch.seed;
  m["threads"] = threads;
  m["shard"] = shard;
  // the layout version of every file family (docs/schema.md), for scripts that check what they read
  nlohmann::ordered_json schema;
  for (const CsvSchema& c : csv_schemas())
    if (c.in_batch_dir) schema[c.file] = c.version;
  m["csv_schema"] = schema;
  return m;
}

std::vector<RunRow> write_summaries(const std::string& dir, const Config& cfg) {
  const double alpha = cfg.eval.alpha;
  std::vector<RunRow> runs = read_runs_csv(dir + "/runs.csv");
  std::string s = summary_csv_header();
  for (const SummaryRow& r : summarize(runs)) s += format_csv(r);
  write_file_atomic(dir + "/summary.csv", s);
  std::string c = comparisons_csv_header();
  for (const ComparisonRow& r : compare_pairs(runs, alpha)) c += format_csv(r);
  write_file_atomic(dir + "/comparisons.csv", c);
  // failure boundaries against difficulty, and their paired differences
  std::string b = boundaries_csv_header();
  const bool posterior = posterior_boundaries(cfg.batch);
  for (const BoundaryRow& r : fitted_boundaries(runs, posterior)) b += format_csv(r);
  write_file_atomic(dir + "/boundaries.csv", b);
  std::string bc = boundary_comparisons_csv_header();
  for (const D50ComparisonRow& r : fitted_d50_comparisons(runs, posterior)) bc += format_csv(r);
  write_file_atomic(dir + "/boundary_comparisons.csv", bc);
  return runs;
}

nlohmann::json read_manifest(const std::string& dir) {
  std::string path = dir + "/manifest.json";
  if (!file_exists(path)) throw UsageError(path + ": missing (not a hopbench batch directory?)");
  nlohmann::json m = nlohmann::json::parse(read_file(path), nullptr, false);
  if (m.is_discarded() || !m.is_object()) throw UsageError(path + ": not valid JSON");
  for (const char* k : {"config_hash", "terrain_set_hash", "shard", "complete"})
    if (!m.contains(k)) throw UsageError(path + ": key '" + k + "' missing");
  return m;
}

std::string batch_config_toml(const Config& cfg) {
  return "# hopbench resolved config: `hopbench run DIR/config.toml` reproduces this batch\n" + to_toml(cfg, true);
}

Config load_dir_config(const std::string& dir) {
  try {
    return load_config(dir + "/config.toml");
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace hop
