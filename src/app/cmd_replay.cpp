// cmd_replay.cpp: `hopbench replay` — one run, traced and drawn.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"
#include "util/errors.h"

namespace hop {

Subcommand add_replay_command(CLI::App& app) {
  struct Args {
    ReplayOptions ro;
    ConfigArgs cfg;  // --set: the same option as run's (app/cli_common.cpp)
    std::vector<std::string> positional;
  };
  auto a = std::make_shared<Args>();
  ReplayOptions& ro = a->ro;
  CLI::App* rep = app.add_subcommand("replay", "replay one run with a trace and a strobe picture");
  rep->add_option("DIR_OR_CONFIG", a->positional,
                  "batch directory (with --terrain), or a config file (with --terrain-file)")
      ->type_name("PATH");
  rep->add_option("--terrain", ro.terrain_index, "terrain index in the batch directory")->check(non_empty());
  rep->add_option("--terrain-file", ro.terrain_file,
                  "replay on this profile (CSV, the format of terrains/T0000.csv): a new run")
      ->check(non_empty())
      ->type_name("FILE")
      ->check(existing_file());
  rep->add_option("--foot", ro.foot, "foot design A, B or C (either case)")
      ->type_name("FOOT")
      ->required()
      ->check(non_empty());
  rep->add_option("--variant", ro.variant, "variant name (default: the first)")->type_name("NAME")->check(non_empty());
  add_set_option(*rep, a->cfg);
  rep->add_flag("--new-run", ro.new_run,
                "with a batch directory: simulate a run the batch did not make (a foot it did not run, or --set)");
  rep->add_option("--svg", ro.svg_file, "write the strobe picture (outline every --strobe-ms) here")
      ->type_name("FILE")
      ->check(non_empty());
  rep->add_option("--trace", ro.trace_file, "write the trace CSV here (every column: docs/replay.md)")
      ->type_name("FILE")
      ->check(non_empty());
  // a period is positive and at least the physics step (replay_run checks both)
  rep->add_option("--strobe-ms", ro.strobe_ms, "period of the strobe picture's outlines, ms (default 50)")
      ->check(non_empty());
  CLI::Option* trace_ms =
      rep->add_option("--trace-ms", ro.trace_ms, "period of the trace rows, ms (default: the --strobe-ms value)")
          ->check(non_empty());
  return {rep, [a, trace_ms] {
            ReplayOptions o = a->ro;
            // 0 stands for "not given" (the strobe period): given, it must be positive
            if (trace_ms->count() > 0 && !(o.trace_ms > 0)) throw UsageError("--trace-ms must be positive");
            o.settings = a->cfg.sets;
            if (o.terrain_file.empty()) {
              if (a->positional.size() != 1 || o.terrain_index < 0)
                throw UsageError(
                    "replay: give a batch directory and --terrain I, or --terrain-file FILE.csv [CONFIG.toml]");
              o.dir = a->positional[0];
            } else {
              if (a->positional.size() > 1 || o.terrain_index >= 0)
                throw UsageError("replay: with --terrain-file give at most a config file, and no --terrain");
              if (!a->positional.empty()) o.config_file = a->positional[0];
            }
            return replay_run(o);
          }};
}

}  // namespace hop
