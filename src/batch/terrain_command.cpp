// terrain_command.cpp: `hopbench terrain` — a generated terrain set (and pictures) without runs.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "batch/output.h"
#include "terrain/difficulty.h"
#include "terrain/generator.h"

namespace hop {

int terrain_command(const Config& cfg, std::uint64_t seed, int count, const std::string& out_dir, bool svg,
                    bool force) {
  try {
    validate_terrain_params(cfg.terrain);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("config: [terrain]: ") + e.what());
  }
  if (count < 1) throw UsageError("--terrains " + std::to_string(count) + ": must be at least 1");
  if (cfg.batch.sampler == "adaptive")
    throw UsageError("batch.sampler = \"adaptive\": each terrain's difficulty is chosen by the batch from its "
                     "results, so only the batch has them: DIR/terrains/T*.csv of a finished batch (hopbench replay "
                     "DIR --terrain I re-runs one); --set batch.sampler=grid gives the grid's levels");
  if (!cfg.batch.difficulties_from.empty())
    throw UsageError("batch.difficulties_from: each terrain's difficulty is " + cfg.batch.difficulties_from +
                     "'s, whose terrains/T*.csv hold them already (hopbench replay DIR --terrain I re-runs one); "
                     "--set batch.difficulties_from= gives the grid's levels");
  OutputDir out(out_dir, force ? OutDirMode::force : OutDirMode::fresh, "terrain");  // held (locked) until the terrains are written
  out.writing();
  const std::vector<double> levels = batch_difficulties(cfg.terrain, seed, count, cfg.batch.levels);
  write_terrains([&](int i) { return generate_terrain(cfg.terrain, seed, i, levels.empty() ? NAN : levels[i]); },
                 count, out_dir, true, svg);
  std::fprintf(stderr, "hopbench: %d terrains -> %s\n", count, out_dir.c_str());
  return 0;
}

}  // namespace hop
