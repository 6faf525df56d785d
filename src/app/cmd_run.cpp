// cmd_run.cpp: `hopbench run` — a batch.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"

namespace hop {

namespace {

struct RunArgs {
  std::string config, out_dir, shard = "1/1", progress = "auto", shard_dirs;
  double progress_interval = 10, shard_wait = 3600;
  int threads = 0;
  ConfigArgs cfg;  // --terrains, --seed, --duration, --feet, --set (app/cli_common.cpp)
  bool resume = false, force = false, allow_large = false;
  std::vector<std::string> terrain_files;
};

}  // namespace

Subcommand add_run_command(CLI::App& app, const std::string& command_line) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "run a batch: every (terrain, foot, variant) of the config");
  run->add_option("CONFIG", a->config, "config file (TOML); default: the built-in default batch")
      ->type_name("FILE")
      ->check(existing_file());
  add_out_option(*run, a->out_dir, "hopbench-out");
  add_terrains_option(*run, a->cfg);
  add_seed_option(*run, a->cfg);
  add_duration_option(*run, a->cfg);
  add_feet_option(*run, a->cfg);
  run->add_option("--threads", a->threads, "worker threads (default: batch.threads, 0 = all cores)")
      ->type_name("INT")
      ->check(CLI::Range(0, 4096));  // the range of batch.threads; 100000 crashed in libgomp
  run->add_option("--shard", a->shard,
                  "run the K-th of N disjoint parts of the batch, e.g. 2/8; auto: K and N of a Slurm array task")
      ->type_name("K/N|auto")
      ->check(non_empty());
  run->add_option("--shard-dirs", a->shard_dirs,
                  "the folders of all shards, %K for the shard number (one of them --out); an adaptive batch "
                  "in shards reads the others' earlier rounds there")
      ->type_name("PATTERN")
      ->check(non_empty());
  run->add_option("--shard-wait", a->shard_wait,
                  "seconds a shard of an adaptive batch waits for the others before a round (default 3600)")
      ->type_name("SEC")
      ->check(CLI::Range(0.0, 604800.0));
  run->add_flag("--resume", a->resume, "finish the missing runs of an existing output directory");
  run->add_flag("--force", a->force,
                "replace the batch in --out (removes only the files hopbench writes; refuses a folder that is not a batch)");
  run->add_option("--terrain-file", a->terrain_files,
                  "run on this profile (CSV, the format of terrains/T0000.csv) instead of generated terrains; "
                  "repeatable")
      ->type_name("FILE")
      ->check(non_empty());
  add_set_option(*run, a->cfg);
  run->add_option("--progress", a->progress,
                  "progress line on stderr: auto (live on a terminal, else plain), always, "
                  "plain (a line every --progress-interval), never")
      ->type_name("WHEN")
      ->check(CLI::IsMember({"auto", "always", "plain", "never"}));
  run->add_option("--progress-interval", a->progress_interval, "seconds between two plain progress lines (default 10)")
      ->type_name("SEC")
      ->check(CLI::Range(0.1, 86400.0));
  run->add_flag("--allow-large", a->allow_large,
                "run a batch beyond the size check (more than 10 000 000 runs, or more than the free disk or half "
                "the memory by estimate)");
  run->get_option("--resume")->excludes("--force");
  return {run, [a, command_line] {
            BatchOptions bo;
            bo.out_dir = a->out_dir;
            bo.threads = a->threads;
            bo.shard = shard_option(a->shard);
            bo.shard_dirs.pattern = a->shard_dirs;
            bo.shard_dirs.wait_s = a->shard_wait;
            bo.resume = a->resume;
            bo.force = a->force;
            bo.allow_large = a->allow_large;
            bo.progress = a->progress == "always"  ? ProgressMode::always
                          : a->progress == "plain" ? ProgressMode::plain
                          : a->progress == "never" ? ProgressMode::never
                                                   : ProgressMode::automatic;
            bo.progress_interval_s = a->progress_interval;
            bo.command_line = command_line;
            return run_batch(build_config(a->config, a->cfg, a->terrain_files), bo);
          }};
}

}  // namespace hop
