// merge.cpp: `hopbench merge` — shard directories into one with the bytes of the unsharded batch.
//
// Nothing is written until every shard has been checked: its manifest (same config, terrain set and
// split, complete), its config.toml (the config its manifest names), and its CSVs — runs.csv holds
// exactly the shard's runs in (terrain, foot, variant) order and parses, strides.csv and events.csv
// hold only rows of those runs in order, and each file has the hash its manifest recorded when the
// shard finished (verify_batch), and one hopbench build made them all (or --allow-mixed). The
// terrain files are copied from the first shard, whose copies hash to the recorded terrain set.
// The merge then writes its journal's head first (so a killed merge is recognised and redone by the
// next one), the files, the manifest and the report, and removes the journal.
#include <fstream>
#include <map>
#include <memory>
#include <tuple>

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "batch/output.h"
#include "batch/verify.h"
#include "eval/csv.h"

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
  if (f[0].empty() || f[0].size() > 9 || f[0].find_first_not_of("0123456789") != std::string::npos)
    throw UsageError(where + ": column 'terrain' is not a number: '" + f[0] + "'");
  k.terrain = std::stoi(f[0]);
  k.foot = f[static_cast<std::size_t>(foot_col)];
  auto it = variant_index.find(f[static_cast<std::size_t>(foot_col + 1)]);
  if (it == variant_index.end()) throw UsageError(where + ": unknown variant '" + f[static_cast<std::size_t>(foot_col + 1)] + "'");
  k.variant = it->second;
  return k;
}

/// What the merge knows of the batch: its plan and the run index of a row's key.
struct BatchKeys {
  const BatchPlan& plan;
  std::map<std::string, int> variant_index;
  explicit BatchKeys(const BatchPlan& p) : plan(p) {
    for (std::size_t v = 0; v < p.variant_configs.size(); ++v)
      variant_index[p.variant_configs[v].variants.front().name] = static_cast<int>(v);
  }
  /// run index of a key, -1 when the batch has no such run
  std::int64_t run_of(const LineKey& k) const {
    int foot = -1;
    for (std::size_t f = 0; f < plan.feet.size(); ++f)
      if (plan.feet[f] == k.foot) foot = static_cast<int>(f);
    if (foot < 0 || k.terrain < 0 || k.terrain >= plan.terrain_count) return -1;
    const std::int64_t nf = static_cast<std::int64_t>(plan.feet.size());
    const std::int64_t nv = static_cast<std::int64_t>(plan.variant_configs.size());
    return (static_cast<std::int64_t>(k.terrain) * nf + foot) * nv + k.variant;
  }
  std::string describe(const LineKey& k) const {
    return "terrain " + std::to_string(k.terrain) + ", foot " + k.foot + ", variant " +
           plan.variant_configs[static_cast<std::size_t>(k.variant)].variants.front().name;
  }
  std::string describe(std::int64_t run) const {
    BatchPlan::RunId id = plan.decode(run);
    return describe(LineKey{id.terrain, plan.feet[static_cast<std::size_t>(id.foot)], id.variant});
  }
};

/// The rows of one CSV of a shard: only runs of the shard, in order; for runs.csv each run exactly
/// once. Throws UsageError naming the file and line.
void check_shard_rows(const std::string& path, const std::string& header, int foot_col, bool one_per_run,
                      const Shard& shard, const BatchKeys& keys) {
  std::ifstream in(path);
  if (!in) throw UsageError("merge: " + path + ": missing");
  std::string line;
  if (!std::getline(in, line) || line + "\n" != header)
    throw UsageError("merge: " + path + ":1: header differs from '" + header.substr(0, header.size() - 1) + "'");
  const std::vector<std::int64_t> expected = keys.plan.shard_runs(shard);
  std::size_t next = 0;  // runs.csv: the index in `expected` of the row to come
  std::int64_t last = -1;
  long n = 1;
  const std::string of_shard = "shard " + shard.str();
  while (std::getline(in, line)) {
    ++n;
    const std::string where = "merge: " + path + ":" + std::to_string(n);
    const LineKey k = line_key(line, foot_col, keys.variant_index, where);
    const std::int64_t r = keys.run_of(k);
    if (r < 0 || !keys.plan.in_shard(r, shard))
      throw UsageError(where + ": a row of " + keys.describe(k) + ", which is not a run of " + of_shard +
                       " (a file of another shard?)");
    if (r < last || (one_per_run && r == last))
      throw UsageError(where + ": the row of " + keys.describe(k) + " is out of order or repeated");
    if (one_per_run) {
      if (r != expected[next])
        throw UsageError("merge: " + path + ": the row of " + keys.describe(expected[next]) + " is missing (before line " +
                         std::to_string(n) + ")");
      ++next;
    }
    last = r;
  }
  if (one_per_run && next < expected.size())
    throw UsageError("merge: " + path + ": " + std::to_string(next) + " rows, " + of_shard + " has " +
                     std::to_string(expected.size()) + " runs: the row of " + keys.describe(expected[next]) +
                     " is missing");
}

/// One shard's CSVs, before anything is written (their bytes: verify_batch).
void check_shard(const std::string& dir, const Shard& shard, const BatchKeys& keys) {
  try {
    (void)read_runs_csv(dir + "/runs.csv");  // every cell parses: the summaries are computed from it
  } catch (const CsvError& e) {
    throw UsageError(std::string("merge: ") + e.what());
  }
  check_shard_rows(dir + "/runs.csv", runs_csv_header(), 2, true, shard, keys);
  check_shard_rows(dir + "/strides.csv", strides_csv_header(), 1, false, shard, keys);
  check_shard_rows(dir + "/events.csv", events_csv_header(), 1, false, shard, keys);
}

/// Shards made by one hopbench (version and commit), or `allow_mixed`. Throws UsageError.
void check_makers(const std::vector<std::string>& dirs, const std::vector<nlohmann::json>& ms, bool allow_mixed) {
  if (allow_mixed || makers_of(ms).size() < 2) return;
  std::string who;
  for (std::size_t i = 0; i < dirs.size(); ++i)
    who += "\n  " + dirs[i] + ": hopbench " + ms[i].value("version", std::string("?")) + " (" +
           ms[i].value("git_commit", std::string("?")) + ")";
  throw UsageError("merge: the shards were made by different hopbench builds, whose runs may differ:" + who +
                   "\nrun them again with one build, or merge them anyway with --allow-mixed (the merged manifest.json "
                   "then names every build under \"made_by\")");
}

// k-way merge of one CSV file over shards whose rows are sorted by (terrain, foot, variant);
// returns the FNV-1a of the file written
std::string merge_csv(const std::vector<std::string>& dirs, const std::string& name, int foot_col,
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
  std::string h = out.hash_hex();
  out.commit();
  return h;
}

bool same_folder(const std::string& a, const std::string& b) {
  struct stat x {}, y {};
  return stat(a.c_str(), &x) == 0 && stat(b.c_str(), &y) == 0 && x.st_dev == y.st_dev && x.st_ino == y.st_ino;
}

/// Each shard folder held (shared) while it is read: none is resumed or re-reported meanwhile.
std::vector<std::unique_ptr<DirLock>> lock_shards(const std::vector<std::string>& dirs) {
  std::vector<std::unique_ptr<DirLock>> locks;
  for (const std::string& d : dirs)
    if (is_directory(d)) {
      try {
        locks.push_back(std::make_unique<DirLock>(d, DirLock::Mode::shared));
      } catch (const RuntimeFailure& e) {
        throw UsageError(std::string("merge: ") + e.what());
      }
    }
  return locks;
}

/// The merged batch's manifest: the shards' times and steps summed (start and end times the first
/// shard's), the whole batch's run count, the shards it came from and the merged files' hashes.
nlohmann::ordered_json merged_manifest(const Config& cfg, const std::string& hash, const std::string& thash,
                                       const std::vector<nlohmann::json>& ms, const BatchPlan& plan,
                                       const std::vector<std::string>& dirs, const nlohmann::ordered_json& files) {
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
  m["made_by"] = makers_of(ms);
  m["files"] = files;
  return m;
}

}  // namespace

int merge_batches(const std::vector<std::string>& dirs, const std::string& out_dir, bool force, bool allow_mixed) {
  if (out_dir.empty()) throw UsageError("--out: empty path (give a folder)");
  if (dirs.empty()) throw UsageError("merge: no shard directories given");
  for (const std::string& d : dirs)
    if (same_folder(d, out_dir)) throw UsageError("merge: --out " + out_dir + " is one of the shards (" + d + ")");
  const std::vector<std::unique_ptr<DirLock>> shard_locks = lock_shards(dirs);
  std::vector<nlohmann::json> ms;
  for (const std::string& d : dirs) ms.push_back(read_manifest(d));
  const std::string hash = ms[0]["config_hash"], thash = ms[0]["terrain_set_hash"];
  int n = -1;
  std::map<int, std::string> seen;
  std::vector<Shard> shards;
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
      throw UsageError("merge: " + dirs[i] + " (shard " + s.str() + ") is incomplete; finish it with 'hopbench run " +
                       dirs[i] + "/config.toml --out " + dirs[i] + " --resume --shard " + s.str() + "'");
    shards.push_back(s);
  }
  std::string missing;
  for (int k = 1; k <= n; ++k)
    if (!seen.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(n);
  if (!missing.empty()) throw UsageError("merge: shard(s) missing: " + missing);

  // the plan of the first shard's config on its own terrain copies (the originals may have moved or changed)
  const Config cfg = load_dir_config(dirs[0]);
  BatchPlan plan = make_plan(with_terrain_copies(cfg, dirs[0]));
  const BatchKeys keys(plan);
  for (std::size_t i = 0; i < dirs.size(); ++i) check_shard(dirs[i], shards[i], keys);
  // then each shard's files against its manifest: config.toml, terrain copies, CSV bytes
  std::vector<BatchCheck> checks;
  for (const std::string& d : dirs) {
    checks.push_back(verify_batch(d));
    require_verified(checks.back(), "merge");
  }
  check_makers(dirs, ms, allow_mixed);

  // every shard checked: now the output folder (refused when not empty, unless --force or a
  // merge's own unfinished output)
  OutputDir out(out_dir, force ? OutDirMode::force : OutDirMode::fresh, "merge");
  out.writing();
  try {
    Journal::create(out_dir + "/journal.log", "merge", config_hash(cfg), "1/1");
    write_file_atomic(out_dir + "/config.toml", read_file_nofollow(dirs[0] + "/config.toml"));
    copy_terrain_copies(dirs[0], out_dir, plan.terrain_count);
    nlohmann::ordered_json files;
    files["runs.csv"] = merge_csv(dirs, "runs.csv", 2, keys.variant_index, out_dir);
    files["strides.csv"] = merge_csv(dirs, "strides.csv", 1, keys.variant_index, out_dir);
    files["events.csv"] = merge_csv(dirs, "events.csv", 1, keys.variant_index, out_dir);
    write_summaries(out_dir, cfg);

    const nlohmann::ordered_json m =
        merged_manifest(cfg, config_hash(cfg), checks[0].terrain_set_hash, ms, plan, dirs, files);
    write_file_atomic(out_dir + "/manifest.json", m.dump(2) + "\n");
    write_report(out_dir);
    // last: until here a killed merge is recognised as this command's own unfinished output
    std::remove((out_dir + "/journal.log").c_str());
  } catch (...) {
    out.discard();  // an I/O failure leaves no half-written merge behind
    throw;
  }
  std::fprintf(stderr, "hopbench: merged %zu shards -> %s\n", dirs.size(), out_dir.c_str());
  return 0;
}

}  // namespace hop
