// cmd_config.cpp: `hopbench config` — the resolved config, or the key reference (docs/config.md).
#include <cstdio>
#include <memory>

#include "app/commands.h"

namespace hop {

Subcommand add_config_command(CLI::App& app) {
  struct Args {
    std::string file;
    bool markdown = false;
    ConfigArgs cfg;  // --set: the same option as run's (app/cli_common.cpp)
  };
  auto a = std::make_shared<Args>();
  CLI::App* cfg = app.add_subcommand("config", "print the resolved config (all keys), or the key reference");
  cfg->add_option("CONFIG", a->file, "config file (TOML)")->type_name("FILE")->check(existing_file());
  add_set_option(*cfg, a->cfg);
  cfg->add_flag("--markdown", a->markdown, "print docs/config.md: every key with unit, range, default");
  return {cfg, [a] {
            std::fputs(a->markdown ? config_markdown().c_str() : to_toml(build_config(a->file, a->cfg), true).c_str(),
                       stdout);
            return 0;
          }};
}

}  // namespace hop
