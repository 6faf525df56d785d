// commands.cpp: merge, compare, report, replay and terrain — commands over batch directories.
#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "batch.h"
#include "batch_files.h"
#include "eval/csv.h"
#include "eval/evaluate.h"
#include "eval/regression.h"
#include "output.h"
#include "report_html.h"
#include "simulation.h"
#include "terrain/generator.h"
#include "terrain/terrain_io.h"

namespace hop {

namespace {

nlohmann::json read_manifest(const std::string& dir) {
  std::string path = dir + "/manifest.json";
  if (!file_exists(path)) throw UsageError(path + ": missing (not a hopbench batch directory?)");
  nlohmann::json m = nlohmann::json::parse(read_file(path), nullptr, false);
  if (m.is_discarded() || !m.is_object()) throw UsageError(path + ": not valid JSON");
  for (const char* k : {"config_hash", "terrain_set_hash", "shard", "complete"})
    if (!m.contains(k)) throw UsageError(path + ": key '" + k + "' missing");
  return m;
}

Config load_dir_config(const std::string& dir) {
  try {
    return load_config(dir + "/config.toml");
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
}

// the (terrain, foot, variant) a CSV line belongs to; `foot_col` is 2 in runs.csv, 1 elsewhere
struct LineKey {
  int terrain = 0;
  std::string foot;
  int variant = 0;
  bool operator<(const LineKey& o) const {
    return std::tie(terrain, foot, variant) < std::tie(o.terrain, o.foot, o.variant);
  }
  bool operator==(const LineKey& o) const {
    return terrain == o.terrain && foot == o.foot && variant == o.variant;
  }
};

LineKey line_key(const std::string& line, int foot_col, const std::map<std::string, int>& variant_index,
                 const std::string& where) {
  std::vector<std::string> f;
  std::size_t pos = 0;
  while (f.size() < static_cast<std::size_t>(foot_col + 2)) {
    std::size_t c = line.find(',', pos);
    if (c == std::string::npos) throw UsageError(where + ": malformed row");
    f.push_back(line.substr(pos, c - pos));
    pos = c + 1;
  }
  LineKey k;
  try {
    k.terrain = std::stoi(f[0]);
  } catch (...) {
    throw UsageError(where + ": column 'terrain' is not a number");
  }
  k.foot = f[static_cast<std::size_t>(foot_col)];
  auto it = variant_index.find(f[static_cast<std::size_t>(foot_col + 1)]);
  if (it == variant_index.end()) throw UsageError(where + ": unknown variant '" + f[static_cast<std::size_t>(foot_col + 1)] + "'");
  k.variant = it->second;
  return k;
}

// k-way merge of one CSV file over shards whose rows are sorted by (terrain, foot, variant)
void merge_csv(const std::vector<std::string>& dirs, const std::string& name, int foot_col,
               const std::map<std::string, int>& variant_index, const std::string& out_dir) {
  struct Source {
    std::ifstream in;
    std::string path, line;
    long lineno = 0;
    bool ok = false;
    LineKey key;
  };
  std::vector<Source> src(dirs.size());
  std::string header;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    Source& s = src[i];
    s.path = dirs[i] + "/" + name;
    s.in.open(s.path);
    if (!s.in) throw UsageError(s.path + ": missing");
    std::string h;
    std::getline(s.in, h);
    if (i == 0) header = h;
    else if (h != header) throw UsageError(s.path + ": header differs from " + src[0].path);
    s.lineno = 1;
  }
  auto advance = [&](Source& s) {
    s.ok = static_cast<bool>(std::getline(s.in, s.line));
    if (s.ok) {
      ++s.lineno;
      s.key = line_key(s.line, foot_col, variant_index, s.path + ":" + std::to_string(s.lineno));
    }
  };
  for (Source& s : src) advance(s);
  AtomicFileWriter out(out_dir + "/" + name);
  out.write(header + "\n");
  for (;;) {
    Source* best = nullptr;
    for (Source& s : src)
      if (s.ok && (!best || s.key < best->key)) best = &s;
    if (!best) break;
    LineKey k = best->key;
    while (best->ok && best->key == k) {
      out.write(best->line + "\n");
      advance(*best);
    }
  }
  out.commit();
}

void copy_file(const std::string& from, const std::string& to) { write_file_atomic(to, read_file(from)); }

}  // namespace

// --- merge ------------------------------------------------------------------------------------

int merge_batches(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw UsageError("merge: no shard directories given");
  std::vector<nlohmann::json> ms;
  for (const std::string& d : dirs) ms.push_back(read_manifest(d));
  const std::string hash = ms[0]["config_hash"], thash = ms[0]["terrain_set_hash"];
  int n = -1;
  std::map<int, std::string> seen;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const auto& m = ms[i];
    if (m["config_hash"] != hash)
      throw UsageError("merge: " + dirs[i] + " was run with a different config than " + dirs[0]);
    if (m["terrain_set_hash"] != thash)
      throw UsageError("merge: " + dirs[i] + " has a different terrain set than " + dirs[0]);
    Shard s = parse_shard(m["shard"].get<std::string>());
    if (n < 0) n = s.count;
    if (s.count != n)
      throw UsageError("merge: " + dirs[i] + " is shard " + s.str() + " of a " + std::to_string(s.count) +
                       "-way split, others of " + std::to_string(n));
    if (seen.count(s.index))
      throw UsageError("merge: shard " + s.str() + " given twice (" + seen[s.index] + " and " + dirs[i] + ")");
    seen[s.index] = dirs[i];
    if (!m["complete"].get<bool>())
      throw UsageError("merge: " + dirs[i] + " (shard " + s.str() + ") is incomplete; finish it with --resume");
  }
  std::string missing;
  for (int k = 1; k <= n; ++k)
    if (!seen.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(n);
  if (!missing.empty()) throw UsageError("merge: shard(s) missing: " + missing);

  Config cfg = load_dir_config(dirs[0]);
  std::map<std::string, int> variant_index;
  for (std::size_t v = 0; v < cfg.variants.size(); ++v) variant_index[cfg.variants[v].name] = static_cast<int>(v);
  prepare_output_dir(out_dir, OutDirMode::fresh);
  copy_file(dirs[0] + "/config.toml", out_dir + "/config.toml");
  copy_file(dirs[0] + "/terrains.csv", out_dir + "/terrains.csv");
  BatchPlan plan = make_plan(cfg);
  write_terrains(plan, out_dir, true);
  merge_csv(dirs, "strides.csv", 1, variant_index, out_dir);
  merge_csv(dirs, "events.csv", 1, variant_index, out_dir);
  merge_csv(dirs, "runs.csv", 2, variant_index, out_dir);
  write_summaries(out_dir, cfg.eval.alpha);

  nlohmann::ordered_json m = manifest_head(cfg, hash, thash, nullptr, "1/1");
  double wall = 0, cpu = 0, simulated = 0;
  long long steps = 0;
  for (const auto& sm : ms) {
    wall += sm.value("wall_seconds", 0.0);
    cpu += sm.value("cpu_seconds", 0.0);
    simulated += sm.value("simulated_seconds", 0.0);
    steps += sm.value("physics_steps", 0LL);
  }
  m["start_time"] = ms[0].value("start_time", std::string());
  m["end_time"] = ms[0].value("end_time", std::string());
  m["wall_seconds"] = wall;  // summed over shards
  m["cpu_seconds"] = cpu;
  m["simulated_seconds"] = simulated;
  m["physics_steps"] = steps;
  m["steps_per_second"] = wall > 0 ? static_cast<double>(steps) / wall : 0.0;
  m["runs_total"] = plan.run_count();
  m["complete"] = true;
  m["merged_from"] = dirs;
  write_file_atomic(out_dir + "/manifest.json", m.dump(2) + "\n");
  write_report_html(out_dir);
  std::fprintf(stderr, "hopbench: merged %zu shards -> %s\n", dirs.size(), out_dir.c_str());
  return 0;
}

// --- compare ----------------------------------------------------------------------------------

int compare_dirs(const std::string& baseline, const std::string& candidate, double alpha, double margin,
                 const std::string& out_csv) {
  if (!(alpha > 0 && alpha < 1)) throw UsageError("--alpha must be in (0, 1)");
  if (!(margin >= 0 && margin <= 1)) throw UsageError("--margin must be in [0, 1]");
  for (const std::string& d : {baseline, candidate})
    if (!file_exists(d + "/runs.csv")) throw UsageError(d + "/runs.csv: missing (not a finished batch?)");
  if (file_exists(baseline + "/manifest.json") && file_exists(candidate + "/manifest.json")) {
    auto a = read_manifest(baseline), b = read_manifest(candidate);
    if (a["terrain_set_hash"] != b["terrain_set_hash"])
      throw UsageError("compare: not comparable: the terrain sets differ (terrain_set_hash " +
                       a["terrain_set_hash"].get<std::string>() + " vs " +
                       b["terrain_set_hash"].get<std::string>() + ")");
  }
  RegressionReport rep;
  try {
    rep = compare_batches(read_runs_csv(baseline + "/runs.csv"), read_runs_csv(candidate + "/runs.csv"),
                          alpha, margin);
  } catch (const NotComparable& e) {
    throw UsageError(std::string("compare: not comparable: ") + e.what());
  } catch (const CsvError& e) {
    throw UsageError(e.what());
  }
  std::fputs(format_regression_table(rep).c_str(), stdout);
  if (!out_csv.empty()) {
    std::string s = regression_csv_header();
    for (const RegressionRow& r : rep.rows) s += format_csv(r);
    write_file_atomic(out_csv, s);
  }
  return rep.regression ? 1 : 0;
}

// --- report -----------------------------------------------------------------------------------

int report_dir(const std::string& dir) {
  if (!file_exists(dir + "/runs.csv")) throw UsageError(dir + "/runs.csv: missing (not a finished batch?)");
  Config cfg = load_dir_config(dir);
  std::vector<RunRow> runs;
  std::vector<StrideRow> strides;
  try {
    runs = read_runs_csv(dir + "/runs.csv");
    strides = read_strides_csv(dir + "/strides.csv");
  } catch (const CsvError& e) {
    throw UsageError(e.what());
  }
  // re-evaluate the stride metrics with the [eval] of DIR/config.toml
  std::map<std::tuple<int, std::string, std::string>, std::vector<StrideRow>> by_run;
  for (const StrideRow& s : strides) by_run[{s.terrain, s.foot, s.variant}].push_back(s);
  std::string out = runs_csv_header();
  for (RunRow& r : runs) {
    recompute_stride_metrics(r, by_run[{r.terrain, r.foot, r.variant}], cfg.eval);
    out += format_csv(r);
  }
  write_file_atomic(dir + "/runs.csv", out);
  write_summaries(dir, cfg.eval.alpha);
  write_report_html(dir);
  return 0;
}

// --- replay -----------------------------------------------------------------------------------

int replay_run(const ReplayOptions& opt) {
  Config cfg;
  Terrain terrain;
  try {
    if (!opt.dir.empty()) {
      cfg = load_dir_config(opt.dir);
    } else {
      cfg = opt.config_file.empty() ? default_config() : load_config(opt.config_file);
    }
    for (const std::string& s : opt.settings) apply_setting(cfg, s, "--set " + s);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  if (opt.foot != "A" && opt.foot != "B" && opt.foot != "C")
    throw UsageError("--foot '" + opt.foot + "': must be A, B or C");
  const Variant* var = &cfg.variants.front();
  if (!opt.variant.empty()) {
    var = nullptr;
    for (const Variant& v : cfg.variants)
      if (v.name == opt.variant) var = &v;
    if (!var) throw UsageError("--variant '" + opt.variant + "': no such variant in the config");
  }
  if (!opt.dir.empty()) {
    BatchPlan plan = make_plan(cfg);
    if (opt.terrain_index < 0 || opt.terrain_index >= plan.terrain_count)
      throw UsageError("--terrain " + std::to_string(opt.terrain_index) + ": the batch has terrains 0.." +
                       std::to_string(plan.terrain_count - 1));
    terrain = plan.terrain(opt.terrain_index);
  } else {
    try {
      terrain = read_terrain_file(opt.terrain_file, 0);
    } catch (const TerrainFileError& e) {
      throw UsageError(e.what());
    }
  }
  if (!(opt.strobe_ms > 0)) throw UsageError("--strobe-ms must be positive");
  Config vc = resolve_variant(cfg, *var);
  ode_init_process();
  ode_init_thread();
  RunOptions ro;
  ro.seed = run_seed(cfg.batch.seed, terrain.index, opt.foot[0], var->name);
  ro.trace_period_s = opt.strobe_ms / 1000.0;
  RunResult rr = simulate_run(terrain, opt.foot[0], vc, var->name, ro);
  RunEvaluation ev = evaluate_run(rr.record, terrain, vc.eval);
  if (!opt.trace_file.empty()) {
    std::ostringstream t;
    write_trace_csv(t, rr.trace);
    write_file_atomic(opt.trace_file, t.str());
  }
  if (!opt.svg_file.empty()) {
    std::string title = "terrain " + std::to_string(terrain.index) + " (" + terrain.terrain_class + "), foot " +
                        opt.foot + ", variant " + var->name + ": " + ev.run.outcome;
    write_file_atomic(opt.svg_file, strobe_svg(terrain, rr.trace, opt.strobe_ms / 1000.0, title));
  }
  std::fputs(runs_csv_header().c_str(), stdout);
  std::fputs(format_csv(ev.run).c_str(), stdout);
  return 0;
}

// --- terrain ----------------------------------------------------------------------------------

int terrain_command(const Config& cfg, std::uint64_t seed, int count, const std::string& out_dir, bool svg) {
  try {
    validate_terrain_params(cfg.terrain);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("config: [terrain]: ") + e.what());
  }
  if (count < 1) throw UsageError("--count must be at least 1");
  prepare_output_dir(out_dir, OutDirMode::fresh);
  write_terrain_set(cfg.terrain, seed, count, out_dir, svg);
  std::fprintf(stderr, "hopbench: %d terrains -> %s\n", count, out_dir.c_str());
  return 0;
}

}  // namespace hop
