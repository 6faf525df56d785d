// cmd_replay.cpp: `hopbench replay` — one run, traced and drawn.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"
#include "util/errors.h"

namespace hop {

Subcommand add_replay_command(CLI::App& app) {
  struct Args {
    ReplayOptions ro;
    std::vector<std::string> positional;
  };
  auto a = std::make_shared<Args>();
  ReplayOptions& ro = a->ro;
  CLI::App* rep = app.add_subcommand("replay", "replay one run with a trace and a strobe picture");
  rep->add_option("DIR_OR_CONFIG", a->positional,
                  "batch directory (with --terrain), or a config file (with --terrain-file)");
  rep->add_option("--terrain", ro.terrain_index, "terrain index in the batch directory");
  rep->add_option("--terrain-file", ro.terrain_file, "a terrain profile (CSV)")->check(non_empty())->check(CLI::ExistingFile);
  rep->add_option("--foot", ro.foot, "foot design A, B or C")->required()->check(non_empty());
  rep->add_option("--variant", ro.variant, "variant name (default: the first)")->check(non_empty());
  rep->add_option("--set", ro.settings, "override any config key, KEY=VALUE; repeatable")->check(non_empty());
  rep->add_option("--svg", ro.svg_file, "write the strobe picture (outline every --strobe-ms) here");
  rep->add_option("--trace", ro.trace_file, "write the trace CSV here");
  rep->add_option("--strobe-ms", ro.strobe_ms, "strobe and trace period, ms (default 50)");
  return {rep, [a] {
            ReplayOptions o = a->ro;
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
