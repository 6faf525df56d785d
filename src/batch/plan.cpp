// plan.cpp: what a batch runs — shards, the run index, terrains and each run's simulator set-up.
#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "batch/batch.h"
#include "terrain/difficulty.h"
#include "terrain/generator.h"
#include "terrain/terrain_io.h"
#include "util/errors.h"
#include "util/hash.h"
#include "util/rng.h"

namespace hop {

Shard parse_shard(const std::string& s) {
  // from_chars, not sscanf("%d"): an out-of-range number is an error, not undefined behaviour
  int k = 0, n = 0;
  auto number = [&s](std::size_t a, std::size_t b, int& out) {
    auto r = std::from_chars(s.data() + a, s.data() + b, out);
    return b > a && r.ec == std::errc() && r.ptr == s.data() + b;
  };
  std::size_t slash = s.find('/');
  if (slash == std::string::npos || !number(0, slash, k) || !number(slash + 1, s.size(), n))
    throw UsageError("--shard '" + s + "': expected K/N, e.g. 1/4");
  if (n < 1 || k < 1 || k > n)
    throw UsageError("--shard '" + s + "': impossible shard (need 1 <= K <= N)");
  return {k, n};
}

Shard slurm_array_shard(const std::function<const char*(const char*)>& env) {
  const std::string where = "--shard auto";
  auto integer = [&](const char* name, bool required, long long& out) {
    const char* v = env(name);
    if (!v) {
      if (!required) return false;
      throw UsageError(where + ": " + name +
                       " is not set; --shard auto must run inside a Slurm array job "
                       "(sbatch --array=1-N), or give --shard K/N");
    }
    const std::string s = v;
    auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || out < 0)
      throw UsageError(where + ": " + name + "='" + s + "' is not a non-negative integer");
    return true;
  };
  long long id = 0, min = 0, count = 0, max = 0;
  integer("SLURM_ARRAY_TASK_ID", true, id);
  integer("SLURM_ARRAY_TASK_MIN", true, min);
  integer("SLURM_ARRAY_TASK_COUNT", true, count);
  const bool has_max = integer("SLURM_ARRAY_TASK_MAX", false, max);
  const std::string ids = "SLURM_ARRAY_TASK_ID=" + std::to_string(id) + ", SLURM_ARRAY_TASK_MIN=" +
                          std::to_string(min) + ", SLURM_ARRAY_TASK_COUNT=" + std::to_string(count);
  if (count < 1 || count > INT_MAX)
    throw UsageError(where + ": SLURM_ARRAY_TASK_COUNT=" + std::to_string(count) + " is out of range (1.." +
                     std::to_string(INT_MAX) + ")");
  if (has_max && max - min + 1 != count)
    throw UsageError(where + ": the array's indices are not " + std::to_string(min) + ".." +
                     std::to_string(min + count - 1) + " (SLURM_ARRAY_TASK_MAX=" + std::to_string(max) + ", " +
                     ids + "): submit a contiguous array, e.g. --array=1-" + std::to_string(count) +
                     ", or give --shard K/N");
  if (id < min || id - min >= count)
    throw UsageError(where + ": " + ids + " is not a shard (need MIN <= ID < MIN + COUNT)");
  return {static_cast<int>(id - min + 1), static_cast<int>(count)};
}

Shard shard_option(const std::string& s) {
  if (s == "auto") return slurm_array_shard([](const char* name) { return std::getenv(name); });
  return parse_shard(s);
}

BatchPlan::RunId BatchPlan::decode(std::int64_t run) const {
  const std::int64_t nv = static_cast<std::int64_t>(variant_configs.size());
  const std::int64_t nf = static_cast<std::int64_t>(feet.size());
  RunId id;
  id.variant = static_cast<int>(run % nv);
  id.foot = static_cast<int>((run / nv) % nf);
  id.terrain = static_cast<int>(run / (nv * nf));
  return id;
}

int BatchPlan::shard_of(std::int64_t run, int count) const {
  const std::int64_t block = static_cast<std::int64_t>(feet.size() * variant_configs.size());
  if (count <= 1 || block <= 0) return 0;
  return static_cast<int>((run % block + run / block) % count);
}

std::vector<std::int64_t> BatchPlan::shard_runs(const Shard& shard) const {
  std::vector<std::int64_t> runs;
  for (std::int64_t r = 0; r < run_count(); ++r)
    if (in_shard(r, shard)) runs.push_back(r);
  return runs;
}

Terrain BatchPlan::terrain(int i) const {
  if (from_files) return read_terrain_file(config.batch.terrain_files[static_cast<std::size_t>(i)], i);
  double d = difficulties.empty() ? NAN : difficulties[static_cast<std::size_t>(i)];
  return generate_terrain(config.terrain, config.batch.seed, i, d);
}

namespace {

std::string metres(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f m", v);
  return b;
}

// the shortest level profile with `need` metres between its start and the end margin (the start rule
// of default_start_x is monotone: the start moves at most half as fast as the end)
double shortest_level_profile(double need, double end_margin) {
  double lo = 0, hi = 1e7;
  for (int i = 0; i < 100 && hi - lo > 1e-6; ++i) {
    Terrain t;
    double mid = 0.5 * (lo + hi);
    t.segments.push_back(Segment{0, 0, mid, 0, Material{}});
    (mid - end_margin - default_start_x(t) >= need ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

void check_terrain_room(const Terrain& t, const SimParams& sim, const std::string& path) {
  const double start = t.start_x, end = t.x_max() - sim.end_margin_m;
  const bool back_ok = start - t.x_min() > sim.start_margin_m;
  if (back_ok && end - start >= kMinRunTravelM) return;
  std::string msg = path + ": too short for a run: the hopper starts at x = " + metres(start) + ", ";
  if (!back_ok)
    msg += "within sim.start_margin_m (" + metres(sim.start_margin_m) + ") of the profile's start, so a run would end at once";
  else
    msg += "the run ends sim.end_margin_m (" + metres(sim.end_margin_m) + ") before x = " + metres(t.x_max()) +
           ", and a run needs " + metres(kMinRunTravelM) + " between them";
  msg += "; a level profile must be at least " +
         metres(std::ceil(100 * shortest_level_profile(kMinRunTravelM, sim.end_margin_m) - 1e-3) / 100) +
         " long (docs/terrain.md)";
  throw UsageError(msg);
}

BatchPlan make_plan(const Config& cfg) {
  BatchPlan p;
  p.config = cfg;
  try {
    validate(cfg, "config");
    validate_terrain_params(cfg.terrain);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("config: [terrain]: ") + e.what());
  }
  p.feet = cfg.batch.feet;
  std::sort(p.feet.begin(), p.feet.end());
  for (const Variant& v : cfg.variants) p.variant_configs.push_back(resolve_variant(cfg, v));
  p.from_files = !cfg.batch.terrain_files.empty();
  p.terrain_count = p.from_files ? static_cast<int>(cfg.batch.terrain_files.size()) : cfg.batch.terrains;
  // adaptive: unknown (NaN) until the round of a terrain chooses it; from another batch: until it is
  // read (batch/adaptive.h)
  if (!p.from_files)
    p.difficulties = cfg.batch.sampler == "adaptive" || !cfg.batch.difficulties_from.empty()
                         ? std::vector<double>(static_cast<std::size_t>(p.terrain_count), NAN)
                         : batch_difficulties(cfg.terrain, cfg.batch.seed, p.terrain_count, cfg.batch.levels);
  if (p.from_files) {
    // every user file is read and checked before anything is written
    for (int i = 0; i < p.terrain_count; ++i) {
      Terrain t;
      try {
        t = p.terrain(i);
      } catch (const TerrainFileError& e) {
        throw UsageError(e.what());
      }
      check_terrain_copy_size(t, cfg.batch.terrain_files[static_cast<std::size_t>(i)], kMaxTerrainFileBytes);
      // room for a run of every variant (sim.* margins may differ between variants)
      for (const Config& vc : p.variant_configs)
        check_terrain_room(t, vc.sim, cfg.batch.terrain_files[static_cast<std::size_t>(i)]);
    }
  }
  return p;
}

void check_terrain_copy_size(const Terrain& t, const std::string& path, std::uint64_t limit) {
  std::ostringstream seg, obs;
  write_segments_csv(t, seg);
  write_obstacles_csv(t, obs);
  const std::uint64_t bytes = std::max(seg.str().size(), obs.str().size());
  if (bytes > limit)
    throw UsageError(path + ": " + std::to_string(t.segments.size()) + " segments, whose copy in the batch's terrains/ "
                     "would be " + std::to_string(bytes) + " bytes, more than the " + std::to_string(limit) +
                     " a terrain file may have (the batch could not be replayed from it); split or simplify the "
                     "profile");
}

SimSetup sim_setup(const Config& cfg, Foot foot) {
  SimSetup s;
  s.foot = foot;
  s.variant = cfg.variants.front().name;
  s.hopper = cfg.hopper;
  s.feet = cfg.feet;
  s.controller = cfg.controller;
  s.sim = cfg.sim;
  s.solver = cfg.solver;
  s.duration_s = cfg.batch.duration_s;
  return s;
}

StartJitter start_jitter(const Config& cfg, int terrain, Foot foot, const std::string& variant) {
  StartJitter j;
  const double sd = cfg.batch.jitter;
  if (!(sd > 0)) return j;
  // the run's own seed: batch seed, terrain, foot, variant and batch.jitter_seed
  const std::string key = "jitter|" + std::to_string(cfg.batch.seed) + "|" + std::to_string(terrain) + "|" + foot_letter(foot) +
                          "|" + variant + "|" + std::to_string(cfg.batch.jitter_seed);
  SplitMix64 rng(seed_hash(key));
  j.x_m = sd * rng.normal();
  j.height_m = sd * rng.normal();
  // angles: the same displacement at the end of the leg; speed: that displacement over 0.1 s
  j.pitch_rad = sd / cfg.hopper.leg_rest_length * rng.normal();
  j.leg_rad = sd / cfg.hopper.leg_rest_length * rng.normal();
  j.vx_m_s = sd / 0.1 * rng.normal();
  return j;
}

SimSetup BatchPlan::setup(const RunId& id) const {
  const Config& cfg = variant_configs[static_cast<std::size_t>(id.variant)];
  Foot foot = Foot::A;
  const std::string& name = feet[static_cast<std::size_t>(id.foot)];
  if (!parse_foot(name, &foot)) throw std::logic_error("the plan's feet hold '" + name + "', not a foot");
  SimSetup s = sim_setup(cfg, foot);
  s.jitter = start_jitter(cfg, id.terrain, s.foot, s.variant);
  return s;
}

}  // namespace hop
