// cmd_terrain.cpp: `hopbench terrain` — terrains only.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"

namespace hop {

Subcommand add_terrain_command(CLI::App& app) {
  struct Args {
    std::string config, out = "hopbench-terrains", seed;
    std::string count;  // empty: batch.terrains; else read as batch.terrains (type, range)
    bool svg = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* ter = app.add_subcommand("terrain", "generate terrains only (terrains.csv, terrains/T*.csv, --svg pictures)");
  ter->add_option("CONFIG", a->config, "config file (TOML); its [terrain] and [batch] are used")
      ->check(CLI::ExistingFile);
  ter->add_option("--seed", a->seed, "batch seed")->check(non_empty());
  ter->add_option("--count", a->count, "number of terrains (default batch.terrains)")->check(non_empty());
  ter->add_option("--out", a->out, "output directory (default ./hopbench-terrains)");
  ter->add_flag("--svg", a->svg, "also write terrains/T0000.svg: ground coloured by friction, obstacles");
  return {ter, [a] {
            std::vector<Shorthand> sh;
            if (!a->seed.empty()) sh.push_back({"--seed", "batch.seed", a->seed});
            if (!a->count.empty()) sh.push_back({"--count", "batch.terrains", a->count});
            Config c = build_config(a->config, sh, {});
            return terrain_command(c, c.batch.seed, c.batch.terrains, a->out, a->svg);
          }};
}

}  // namespace hop
