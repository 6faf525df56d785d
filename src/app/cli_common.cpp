// cli_common.cpp: what the subcommands share.
#include "app/commands.h"

namespace hop {

Config build_config(const std::string& file, const std::vector<Shorthand>& shorthands,
                    const std::vector<std::string>& sets, const std::vector<std::string>& terrain_files) {
  Config c = file.empty() ? default_config() : load_config(file);
  for (const Shorthand& s : shorthands)
    apply_setting(c, s.key + "=" + s.value, s.option + " '" + s.value + "' (" + s.key + ")");
  if (!terrain_files.empty()) set_key(c, "batch.terrain_files", terrain_files, "--terrain-file");
  for (const std::string& s : sets) apply_setting(c, s, "--set " + s);
  resolve_terrain_paths(c, "");  // paths given on the command line: from the working directory
  validate(c, "command line");
  return c;
}

CLI::Validator non_empty() {
  return CLI::Validator([](std::string& v) { return v.empty() ? std::string("empty value") : std::string(); },
                        "NOT EMPTY");
}

}  // namespace hop
