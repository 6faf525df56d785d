// cmd_tune.cpp: `hopbench tune` — each foot at its own tuning (docs/tuning.md).
#include <memory>

#include "app/commands.h"
#include "tune/tune.h"

namespace hop {

namespace {

struct TuneArgs {
  std::string config, out_dir;
  int threads = 0;
  ConfigArgs cfg;  // --terrains, --seed, --duration, --feet, --set (app/cli_common.cpp)
  bool resume = false, force = false;
};

}  // namespace

Subcommand add_tune_command(CLI::App& app, const std::string& command_line) {
  auto a = std::make_shared<TuneArgs>();
  CLI::App* tune = app.add_subcommand(
      "tune", "tune the [tune] parameters for each foot of tune.feet (NLopt or CMA-ES; every evaluation a batch of the training "
              "terrains), then compare the default with the tuned config on held-out terrains");
  tune->add_option("CONFIG", a->config, "config file (TOML) with its [tune] section; default: the built-in defaults")
      ->type_name("FILE")
      ->check(existing_file());
  add_out_option(*tune, a->out_dir, "hopbench-tune");
  add_duration_option(*tune, a->cfg);
  add_set_option(*tune, a->cfg);
  tune->add_option("--threads", a->threads, "worker threads (default: batch.threads, 0 = all cores)")
      ->type_name("INT")
      ->check(CLI::Range(0, 4096));
  tune->add_flag("--resume", a->resume, "finish a stopped tune in --out (its finished evaluations are kept)");
  tune->add_flag("--force", a->force, "replace the tune in --out (refuses a folder that holds no tune)");
  tune->get_option("--resume")->excludes("--force");
  return {tune, [a, command_line] {
            TuneOptions o;
            o.out_dir = a->out_dir;
            o.threads = a->threads;
            o.resume = a->resume;
            o.force = a->force;
            o.command_line = command_line;
            return run_tune(build_config(a->config, a->cfg), o);
          }};
}

}  // namespace hop
