// cli_common.cpp: what the subcommands share — the config they build and the options that set
// config keys (one definition each, registered by every command that takes it).
#include "app/commands.h"

namespace hop {

Config build_config(const std::string& file, const std::vector<Shorthand>& shorthands,
                    const std::vector<std::string>& sets, const std::vector<std::string>& terrain_files) {
  Config c = default_config();
  ConfigErrors errors;  // every bad key of the file and every bad option is named, not only the first
  if (!file.empty()) errors.attempt([&] { c = load_config(file); });
  for (const Shorthand& s : shorthands)
    errors.attempt(
        [&] { apply_setting(c, s.key + "=" + s.value, s.option + " '" + s.value + "' (" + s.key + ")"); });
  if (!terrain_files.empty())
    errors.attempt([&] { set_key(c, "batch.terrain_files", terrain_files, "--terrain-file"); });
  for (const std::string& s : sets) errors.attempt([&] { apply_setting(c, s, "--set " + s); });
  errors.throw_if_any();
  resolve_terrain_paths(c, "");  // paths given on the command line: from the working directory
  validate(c, "command line");
  return c;
}

Config build_config(const std::string& file, const ConfigArgs& args, const std::vector<std::string>& terrain_files) {
  return build_config(file, args.shorthands(), args.sets, terrain_files);
}

std::vector<Shorthand> ConfigArgs::shorthands() const {
  // an option given is never empty (non_empty), so "" means "not given"
  std::vector<Shorthand> sh;
  if (!terrains.empty()) sh.push_back({terrains_option, "batch.terrains", terrains});
  if (!seed.empty()) sh.push_back({"--seed", "batch.seed", seed});
  if (!duration.empty()) sh.push_back({"--duration", "batch.duration_s", duration});
  if (!feet.empty()) sh.push_back({"--feet", "batch.feet", feet});
  return sh;
}

// The shorthands are kept as text and read by the config reader, so that their type and range are
// the key's and the message names option and key alike; type_name shows the type in --help.
CLI::Option* add_set_option(CLI::App& cmd, ConfigArgs& a) {
  return cmd.add_option("--set", a.sets, "override any config key (docs/config.md), KEY=VALUE; repeatable")
      ->type_name("KEY=VALUE")
      ->check(non_empty());
}

CLI::Option* add_terrains_option(CLI::App& cmd, ConfigArgs& a) {
  return cmd.add_option("--terrains", a.terrains, "number of generated terrains (batch.terrains)")
      ->type_name("INT")
      ->check(non_empty());
}

CLI::Option* add_seed_option(CLI::App& cmd, ConfigArgs& a) {
  return cmd.add_option("--seed", a.seed, "batch seed: every terrain and run derives from it (batch.seed)")
      ->type_name("UINT")
      ->check(non_empty());
}

CLI::Option* add_duration_option(CLI::App& cmd, ConfigArgs& a) {
  return cmd.add_option("--duration", a.duration, "simulated seconds per run at most (batch.duration_s)")
      ->type_name("FLOAT")
      ->check(non_empty());
}

CLI::Option* add_feet_option(CLI::App& cmd, ConfigArgs& a) {
  return cmd.add_option("--feet", a.feet, "foot designs, any of A, B, C, e.g. A,C; either case (batch.feet)")
      ->type_name("LIST")
      ->check(non_empty());
}

CLI::Option* add_out_option(CLI::App& cmd, std::string& dir, const std::string& default_dir) {
  dir = default_dir;
  return cmd.add_option("--out", dir, "output directory (default ./" + default_dir + ")")->type_name("DIR");
}

CLI::Validator non_empty() {
  return CLI::Validator([](std::string& v) { return v.empty() ? std::string("empty value") : std::string(); },
                        "");  // no description: --help shows the type (INT, FILE), not a tag
}

CLI::Validator existing_file() {
  CLI::Validator v = CLI::ExistingFile;
  v.description("");
  return v;
}

}  // namespace hop
