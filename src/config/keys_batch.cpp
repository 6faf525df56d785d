// keys_batch.cpp: the [batch] keys.
#include "config/key_decl.h"

namespace hop {

void add_batch_keys(std::vector<KeyDef>& k) {
  k.push_back(
      HOP_SEED_KEY("batch.seed", "batch seed: every terrain and run derives its randomness from it", batch.seed));
  k.push_back(HOP_INT_KEY("batch.terrains", "", 1, 1000000, "number of generated terrains", batch.terrains));
  k.push_back(HOP_REAL_KEY("batch.duration_s", "s", 0.1, 3600,
                           "simulated time per run at most (a run also ends at a fall or the end of the terrain)",
                           batch.duration_s));
  k.push_back(HOP_LIST_KEY("batch.feet", "foot designs to run, each of A, B, C (either case: stored as A, B, C)",
                           batch.feet, "A", "B", "C"));
  k.push_back(HOP_LIST_KEY("batch.terrain_files",
                           "terrain profiles (CSV, format of terrains/T0000.csv) to run instead of generated ones; a "
                           "relative path is relative to the config file's folder (on the command line: to the working "
                           "directory), and the resolved config.toml holds them absolute",
                           batch.terrain_files));
  k.push_back(HOP_INT_KEY("batch.threads", "", 0, 4096, "worker threads; 0 = all cores", batch.threads));
  k.push_back(HOP_INT_KEY("batch.levels", "", 0, 1000,
                          "difficulty levels per terrain class: each class's terrains spread evenly over levels "
                          "d = 0 .. 1 that set its knobs (docs/terrain.md); 0 = no levels, the [terrain] ranges apply",
                          batch.levels));
  k.push_back(HOP_REAL_KEY("batch.jitter", "m", 0, 0.1,
                           "standard deviation of each run's start position and height (pitch, leg angle and speed "
                           "scaled from it, docs/batch.md), drawn from the run's own seed; 0 = off",
                           batch.jitter));
  k.push_back(HOP_SEED_KEY("batch.jitter_seed",
                           "mixed into every run's jitter draw: another value gives another sample of the same batch",
                           batch.jitter_seed));
  k.push_back(::hop::choice_key("batch.sampler", {"grid", "adaptive"},
                                "how terrain difficulties are set: grid = batch.levels fixed levels; adaptive = in "
                                "rounds, each class's next difficulties chosen from the failure-boundary posterior of "
                                "every design (Psi method, docs/evaluation.md); needs batch.levels > 0",
                                [](Config& c) -> std::string& { return c.batch.sampler; }));
  k.push_back(HOP_INT_KEY("batch.round_size", "", 1, 100000,
                          "batch.sampler = adaptive: terrains per round; the difficulties of a round are chosen from "
                          "the results of all earlier rounds",
                          batch.round_size));
  k.push_back(reading_key(late_key(::hop::choice_key(
      "batch.boundary_fit", {"auto", "logistic", "posterior"},
      "how boundaries.csv and compare find each d50: logistic = the maximum-likelihood fit with its profile "
      "interval (none where the data separate); posterior = the posterior median and 95 % credible interval over "
      "(d50, slope, lapse), every cell with two difficulties gets one; auto = posterior for batch.sampler = "
      "adaptive, else logistic (docs/evaluation.md)",
      [](Config& c) -> std::string& { return c.batch.boundary_fit; }))));
  k.push_back(late_key(::hop::choice_key(
      "batch.difficulties_from", {},
      "a finished batch folder: each terrain runs at the difficulty of the same terrain in its terrains.csv (an "
      "adaptive batch's chosen ones: its design replayed, so that compare pairs every terrain); needs batch.sampler "
      "= grid, batch.levels > 0 and the same terrains (seed, count, classes); a relative path is relative to the "
      "config file's folder (on the command line: to the working directory), and the resolved config.toml holds "
      "it absolute; empty = off (docs/evaluation.md, \"A replayed design\")",
      [](Config& c) -> std::string& { return c.batch.difficulties_from; })));
}

bool posterior_boundaries(const BatchParams& b) {
  return b.boundary_fit == "posterior" ||
         (b.boundary_fit == "auto" && (b.sampler == "adaptive" || !b.difficulties_from.empty()));
}

}  // namespace hop
