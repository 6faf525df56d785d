// adaptive_shards.cpp: the rows of the other shards' runs of a sharded adaptive batch, read from
// their folders (journal while running, runs.csv when finished), waiting for the shards behind.
#include "batch/adaptive_shards.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "batch/adaptive.h"
#include "batch/output.h"
#include "eval/csv.h"
#include "util/files.h"

namespace hop {

namespace {

std::string normalized(const std::string& path) {
  return std::filesystem::absolute(std::filesystem::path(path)).lexically_normal().string();
}

/// The run index of a row of this plan, -1 when the plan has no such run.
std::int64_t run_index_of(const BatchPlan& plan, const RunRow& r) {
  const auto foot = std::find(plan.feet.begin(), plan.feet.end(), r.foot) - plan.feet.begin();
  std::int64_t variant = -1;
  for (std::size_t v = 0; v < plan.variant_configs.size(); ++v)
    if (plan.variant_configs[v].variants.front().name == r.variant) variant = static_cast<std::int64_t>(v);
  if (foot >= static_cast<std::ptrdiff_t>(plan.feet.size()) || variant < 0 || r.terrain < 0 ||
      r.terrain >= plan.terrain_count)
    return -1;
  const auto nf = static_cast<std::int64_t>(plan.feet.size());
  const auto nv = static_cast<std::int64_t>(plan.variant_configs.size());
  return (static_cast<std::int64_t>(r.terrain) * nf + foot) * nv + variant;
}

/// Adds to `rows` the runs of `want` that shard `shard` (its folder `dir`) has finished. Returns what
/// the folder holds instead when it is not (yet) that shard of this batch, else "".
std::string read_shard_folder(const BatchPlan& plan, const std::string& dir, const std::string& shard,
                              const std::string& config_hash, const std::set<std::int64_t>& want,
                              std::map<std::int64_t, RunRow>& rows) {
  const std::string journal = dir + "/journal.log";
  if (path_kind(journal) == PathKind::regular) {
    try {
      const Journal j(journal, true);  // read-only: a record being written is skipped, never cut
      if (j.head().kind != "run" || j.head().config_hash != config_hash || j.head().shard != shard)
        return journal + " is the journal of another batch or shard (" + j.head().kind + " " + j.head().config_hash +
               " " + j.head().shard + ")";
      for (std::int64_t r : want)
        if (j.has(r)) rows[r] = parse_run_row(j.read(r).runs_line, journal + ": run " + std::to_string(r));
      return "";
    } catch (const RuntimeFailure&) {
      return journal + " cannot be read yet";  // replaced or removed meanwhile: the next look finds it
    }
  }
  const std::string manifest = dir + "/manifest.json";
  if (path_kind(manifest) != PathKind::regular) return dir + " holds no batch yet";
  const nlohmann::json m = nlohmann::json::parse(read_file(manifest), nullptr, false);
  if (!m.is_object() || m.value("complete", false) != true) return manifest + " is not of a finished batch yet";
  if (m.value("config_hash", std::string()) != config_hash || m.value("shard", std::string()) != shard)
    return manifest + " is of another batch or shard";
  for (const RunRow& r : read_runs_csv(dir + "/runs.csv")) {
    const std::int64_t i = run_index_of(plan, r);
    if (want.count(i)) rows[i] = r;
  }
  return "";
}

}  // namespace

std::string ShardDirs::dir(int k) const {
  std::string out = pattern;
  for (std::size_t p = out.find("%K"); p != std::string::npos; p = out.find("%K", p))
    out.replace(p, 2, std::to_string(k));
  return out;
}

void check_shard_dirs(const BatchPlan& plan, const BatchOptions& opt) {
  const ShardDirs& dirs = opt.shard_dirs;
  if (dirs.pattern.empty()) {
    if (is_adaptive(plan) && opt.shard.count > 1)
      throw UsageError("--shard " + opt.shard.str() + ": an adaptive batch (batch.sampler = \"adaptive\") split "
                       "into shards needs --shard-dirs PATTERN, the shards' folders with %K for the shard number "
                       "(e.g. --out out/shard-" + std::to_string(opt.shard.index) + " --shard-dirs 'out/shard-%K'): "
                       "before each round every shard reads the earlier rounds' runs of the others");
    return;
  }
  if (dirs.pattern.find("%K") == std::string::npos)
    throw UsageError("--shard-dirs '" + dirs.pattern + "': no %K (the shard number) in it");
  if (normalized(dirs.dir(opt.shard.index)) != normalized(opt.out_dir))
    throw UsageError("--shard-dirs '" + dirs.pattern + "': shard " + opt.shard.str() + "'s folder would be " +
                     dirs.dir(opt.shard.index) + ", but --out is " + opt.out_dir);
}

bool read_other_shards(const BatchPlan& plan, const Shard& shard, const ShardDirs& dirs,
                       const std::string& config_hash, const std::vector<std::int64_t>& runs,
                       const std::string& what, const std::function<bool()>& stop,
                       std::map<std::int64_t, RunRow>& rows) {
  std::map<int, std::set<std::int64_t>> missing;  // shard (1-based) -> its runs not read yet
  for (std::int64_t r : runs) missing[plan.shard_of(r, shard.count) + 1].insert(r);
  const auto start = std::chrono::steady_clock::now();
  auto pause = std::chrono::milliseconds(50);
  bool said = false;
  for (;;) {
    std::string why;
    int behind = 0;
    for (auto it = missing.begin(); it != missing.end();) {
      const std::string dir = dirs.dir(it->first);
      const std::string note =
          read_shard_folder(plan, dir, std::to_string(it->first) + "/" + std::to_string(shard.count), config_hash,
                            it->second, rows);
      for (auto r = it->second.begin(); r != it->second.end();) r = rows.count(*r) ? it->second.erase(r) : std::next(r);
      if (it->second.empty()) {
        it = missing.erase(it);
        continue;
      }
      if (!behind) {
        behind = it->first;
        why = std::to_string(it->second.size()) + " of its runs of " + what + " not there yet" +
              (note.empty() ? "" : "; " + note);
      }
      ++it;
    }
    if (missing.empty()) return true;
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string who = "shard " + std::to_string(behind) + "/" + std::to_string(shard.count) + " (" +
                            dirs.dir(behind) + ")";
    if (stop() || waited > dirs.wait_s) {
      std::fprintf(stderr, "hopbench: shard %s %s %s: %s\n", shard.str().c_str(),
                   stop() ? "stopped while waiting for" : ("waited " + std::to_string(std::lround(waited)) +
                                                           " s (--shard-wait) for").c_str(),
                   who.c_str(), why.c_str());
      return false;
    }
    if (!said && waited > 1.0) {
      std::fprintf(stderr, "hopbench: shard %s waits for %s: %s\n", shard.str().c_str(), who.c_str(), why.c_str());
      said = true;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::milliseconds(2000));
  }
}

}  // namespace hop
