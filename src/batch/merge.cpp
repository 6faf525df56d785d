// merge.cpp: `hopbench merge` — shard directories into one with the bytes of the unsharded batch.
#include <fstream>
#include <map>
#include <tuple>

#include <nlohmann/json.hpp>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "batch/output.h"

namespace hop {

namespace {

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
  write_report(out_dir);
  std::fprintf(stderr, "hopbench: merged %zu shards -> %s\n", dirs.size(), out_dir.c_str());
  return 0;
}

}  // namespace hop
