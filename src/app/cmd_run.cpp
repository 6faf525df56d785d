// cmd_run.cpp: `hopbench run` — a batch.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"

namespace hop {

namespace {

struct RunArgs {
  std::string config, out_dir = "hopbench-out", shard = "1/1", progress = "auto";
  int threads = 0;
  std::string terrains, seed, duration, feet;  // validated by the config reader (range, type)
  bool resume = false, force = false;
  std::vector<std::string> terrain_files, sets;
};

// the shorthands are batch.* keys, applied before --set (an option given is never empty: non_empty)
std::vector<Shorthand> shorthands(const RunArgs& a) {
  std::vector<Shorthand> sh;
  if (!a.terrains.empty()) sh.push_back({"--terrains", "batch.terrains", a.terrains});
  if (!a.seed.empty()) sh.push_back({"--seed", "batch.seed", a.seed});
  if (!a.duration.empty()) sh.push_back({"--duration", "batch.duration_s", a.duration});
  if (!a.feet.empty()) sh.push_back({"--feet", "batch.feet", a.feet});
  return sh;
}

}  // namespace

Subcommand add_run_command(CLI::App& app, const std::string& command_line) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "run a batch: every (terrain, foot, variant) of the config");
  run->add_option("CONFIG", a->config, "config file (TOML); default: the built-in default batch")
      ->check(CLI::ExistingFile);
  run->add_option("--out", a->out_dir, "output directory (default ./hopbench-out)");
  run->add_option("--terrains", a->terrains, "number of generated terrains (batch.terrains)")->check(non_empty());
  run->add_option("--seed", a->seed, "batch seed (batch.seed)")->check(non_empty());
  run->add_option("--duration", a->duration, "simulated seconds per run at most (batch.duration_s)")->check(non_empty());
  run->add_option("--feet", a->feet, "foot designs, e.g. A,B,C (batch.feet)")->check(non_empty());
  run->add_option("--threads", a->threads, "worker threads (default: batch.threads, 0 = all cores)")
      ->check(CLI::Range(0, 4096));  // the range of batch.threads; 100000 crashed in libgomp
  run->add_option("--shard", a->shard, "run the K-th of N disjoint parts of the batch, e.g. 2/8")->check(non_empty());
  run->add_flag("--resume", a->resume, "finish the missing runs of an existing output directory");
  run->add_flag("--force", a->force,
                "replace the batch in --out (removes only the files hopbench writes; refuses a folder that is not a batch)");
  run->add_option("--terrain-file", a->terrain_files,
                  "run on this profile (CSV) instead of generated terrains; repeatable")
      ->check(non_empty());
  run->add_option("--set", a->sets, "override any config key, KEY=VALUE; repeatable")->check(non_empty());
  run->add_option("--progress", a->progress, "progress line on stderr")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  run->get_option("--resume")->excludes("--force");
  return {run, [a, command_line] {
            BatchOptions bo;
            bo.out_dir = a->out_dir;
            bo.threads = a->threads;
            bo.shard = parse_shard(a->shard);
            bo.resume = a->resume;
            bo.force = a->force;
            bo.progress = a->progress == "always"  ? ProgressMode::always
                          : a->progress == "never" ? ProgressMode::never
                                                   : ProgressMode::automatic;
            bo.command_line = command_line;
            return run_batch(build_config(a->config, shorthands(*a), a->sets, a->terrain_files), bo);
          }};
}

}  // namespace hop
