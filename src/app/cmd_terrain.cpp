// cmd_terrain.cpp: `hopbench terrain` — terrains only.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"
#include "util/errors.h"

namespace hop {

Subcommand add_terrain_command(CLI::App& app) {
  struct Args {
    std::string config, out;
    ConfigArgs cfg;     // --terrains, --seed, --set: the same options as run's (app/cli_common.cpp)
    std::string count;  // --count: --terrains by its older, documented name, kept as an alias
    bool svg = false, force = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* ter = app.add_subcommand("terrain", "generate terrains only (terrains.csv, terrains/T*.csv, --svg pictures)");
  ter->add_option("CONFIG", a->config, "config file (TOML); its [terrain] and [batch] are used")
      ->type_name("FILE")
      ->check(existing_file());
  add_terrains_option(*ter, a->cfg);
  add_seed_option(*ter, a->cfg);
  add_set_option(*ter, a->cfg);
  add_out_option(*ter, a->out, "hopbench-terrains");
  ter->add_flag("--svg", a->svg, "also write terrains/T0000.svg: ground coloured by friction, obstacles");
  ter->add_flag("--force", a->force,
                "replace the terrain set in --out (finished or interrupted; only the files hopbench terrain writes)");
  ter->add_option("--count", a->count, "the same as --terrains (its older name, kept)")
      ->type_name("INT")
      ->check(non_empty())
      ->group("Aliases");
  return {ter, [a] {
            ConfigArgs args = a->cfg;
            if (!a->count.empty() && !args.terrains.empty())
              throw UsageError("--count is the same as --terrains: give one of them");
            if (!a->count.empty()) {
              args.terrains = a->count;
              args.terrains_option = "--count";
            }
            Config c = build_config(a->config, args);
            return terrain_command(c, c.batch.seed, c.batch.terrains, a->out, a->svg, a->force);
          }};
}

}  // namespace hop
