// plan.cpp: what a batch runs — shards, the run index, terrains and each run's simulator set-up.
#include <algorithm>
#include <charconv>

#include "batch/batch.h"
#include "terrain/generator.h"
#include "terrain/terrain_io.h"
#include "util/errors.h"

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

BatchPlan::RunId BatchPlan::decode(std::int64_t run) const {
  const std::int64_t nv = static_cast<std::int64_t>(variant_configs.size());
  const std::int64_t nf = static_cast<std::int64_t>(feet.size());
  RunId id;
  id.variant = static_cast<int>(run % nv);
  id.foot = static_cast<int>((run / nv) % nf);
  id.terrain = static_cast<int>(run / (nv * nf));
  return id;
}

Terrain BatchPlan::terrain(int i) const {
  if (from_files) return read_terrain_file(config.batch.terrain_files[static_cast<std::size_t>(i)], i);
  return generate_terrain(config.terrain, config.batch.seed, i);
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
  if (p.from_files) {
    // every user file is read and checked before anything is written
    for (int i = 0; i < p.terrain_count; ++i) {
      try {
        (void)p.terrain(i);
      } catch (const TerrainFileError& e) {
        throw UsageError(e.what());
      }
    }
  }
  return p;
}

SimSetup sim_setup(const Config& cfg, char foot) {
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

SimSetup BatchPlan::setup(const RunId& id) const {
  return sim_setup(variant_configs[static_cast<std::size_t>(id.variant)], feet[static_cast<std::size_t>(id.foot)][0]);
}

}  // namespace hop
