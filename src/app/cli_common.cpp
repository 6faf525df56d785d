// cli_common.cpp: what the subcommands share.
#include "app/commands.h"

namespace hop {

Config build_config(const std::string& file, const std::vector<std::string>& shorthands,
                    const std::vector<std::string>& sets) {
  Config c = file.empty() ? default_config() : load_config(file);
  for (const std::string& s : shorthands) apply_setting(c, s, "command line (" + s + ")");
  for (const std::string& s : sets) apply_setting(c, s, "--set " + s);
  validate(c, "command line");
  return c;
}

}  // namespace hop
