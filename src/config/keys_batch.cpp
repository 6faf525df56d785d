// keys_batch.cpp: the [batch] keys.
#include "config/config.h"

namespace hop {

void add_batch_keys(std::vector<KeyDef>& k) {
  k.push_back(seed_key("batch.seed", "batch seed: every terrain and run derives its randomness from it",
                       [](Config& c) -> std::uint64_t& { return c.batch.seed; }));
  k.push_back(int_key("batch.terrains", "", 1, 1000000, "number of generated terrains",
                      [](Config& c) -> int& { return c.batch.terrains; }));
  k.push_back(real_key("batch.duration_s", "s", 0.1, 3600,
                       "simulated time per run at most (a run also ends at a fall or the end of the terrain)",
                       [](Config& c) -> double& { return c.batch.duration_s; }));
  KeyDef feet;
  feet.name = "batch.feet";
  feet.type = KeyType::StringList;
  feet.doc = "foot designs to run, each of A, B, C (either case: stored as A, B, C)";
  feet.choices = foot_names();
  feet.list_field = [](Config& c) -> std::vector<std::string>& { return c.batch.feet; };
  k.push_back(feet);
  KeyDef files;
  files.name = "batch.terrain_files";
  files.type = KeyType::StringList;
  files.doc = "terrain profiles (CSV, format of terrains/T0000.csv) to run instead of generated ones; a relative "
              "path is relative to the config file's folder (on the command line: to the working directory), and "
              "the resolved config.toml holds them absolute";
  files.list_field = [](Config& c) -> std::vector<std::string>& { return c.batch.terrain_files; };
  k.push_back(files);
  k.push_back(int_key("batch.threads", "", 0, 4096, "worker threads; 0 = all cores",
                      [](Config& c) -> int& { return c.batch.threads; }));
  k.push_back(int_key("batch.levels", "", 0, 1000,
                      "difficulty levels per terrain class: each class's terrains spread evenly over levels "
                      "d = 0 .. 1 that set its knobs (docs/terrain.md); 0 = no levels, the [terrain] ranges apply",
                      [](Config& c) -> int& { return c.batch.levels; }));
  k.push_back(real_key("batch.jitter", "m", 0, 0.1,
                       "standard deviation of each run's start position and height (pitch, leg angle and speed "
                       "scaled from it, docs/batch.md), drawn from the run's own seed; 0 = off",
                       [](Config& c) -> double& { return c.batch.jitter; }));
  k.push_back(seed_key("batch.jitter_seed",
                       "mixed into every run's jitter draw: another value gives another sample of the same batch",
                       [](Config& c) -> std::uint64_t& { return c.batch.jitter_seed; }));
  k.push_back(choice_key("batch.sampler", {"grid", "adaptive"},
                         "how terrain difficulties are set: grid = batch.levels fixed levels; adaptive = in rounds, "
                         "each class's next difficulties chosen from the failure-boundary posterior of every design "
                         "(Psi method, docs/evaluation.md); needs batch.levels > 0",
                         [](Config& c) -> std::string& { return c.batch.sampler; }));
  k.push_back(int_key("batch.round_size", "", 1, 100000,
                      "batch.sampler = adaptive: terrains per round; the difficulties of a round are chosen from "
                      "the results of all earlier rounds",
                      [](Config& c) -> int& { return c.batch.round_size; }));
}

}  // namespace hop
