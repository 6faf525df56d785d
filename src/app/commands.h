// commands.h: the subcommands of the hopbench executable, one file each (app/cmd_*.cpp).
//
// Each add_*_command registers its options on the CLI11 app and returns the function that runs it
// once the command line is parsed; the options live in the closure. The work itself is done by the
// plain C++ commands of the batch layer (batch/batch.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "config/config.h"

namespace hop {

/// A registered subcommand: its CLI11 node and what runs it (returns the exit status).
struct Subcommand {
  CLI::App* cli = nullptr;
  std::function<int()> run;
};

Subcommand add_run_command(CLI::App& app, const std::string& command_line);
Subcommand add_terrain_command(CLI::App& app);
Subcommand add_replay_command(CLI::App& app);
Subcommand add_report_command(CLI::App& app);
Subcommand add_compare_command(CLI::App& app);
Subcommand add_merge_command(CLI::App& app);
Subcommand add_config_command(CLI::App& app);
Subcommand add_chaos_command(CLI::App& app);
Subcommand add_verify_command(CLI::App& app);
Subcommand add_tune_command(CLI::App& app, const std::string& command_line);
Subcommand add_subsets_command(CLI::App& app);

/// A shorthand option for a config key: `--terrains 100` sets batch.terrains (messages name the option).
struct Shorthand {
  std::string option, key, value;
};

/// The options that set config keys. Each is defined once (add_*_option below) and every command
/// that takes it — run, terrain, replay, config — registers that one definition, so the same flag
/// sets the same key, is checked the same way and has the same help everywhere.
struct ConfigArgs {
  std::vector<std::string> sets;               ///< --set KEY=VALUE, in order
  std::string terrains, seed, duration, feet;  ///< the batch.* shorthands; "" = not given
  std::string terrains_option = "--terrains";  ///< how batch.terrains was given (terrain's old --count)
  /// The shorthands given, in the order run applies them (before --set).
  std::vector<Shorthand> shorthands() const;
};

/// --set KEY=VALUE (repeatable): any config key, applied after the config file and the shorthands.
CLI::Option* add_set_option(CLI::App& cmd, ConfigArgs& a);
/// --terrains N: batch.terrains.
CLI::Option* add_terrains_option(CLI::App& cmd, ConfigArgs& a);
/// --seed S: batch.seed.
CLI::Option* add_seed_option(CLI::App& cmd, ConfigArgs& a);
/// --duration SEC: batch.duration_s.
CLI::Option* add_duration_option(CLI::App& cmd, ConfigArgs& a);
/// --feet A,B,C: batch.feet (letters in either case).
CLI::Option* add_feet_option(CLI::App& cmd, ConfigArgs& a);
/// --out DIR: the output directory of run and terrain (`default_dir` when not given).
CLI::Option* add_out_option(CLI::App& cmd, std::string& dir, const std::string& default_dir);

/// The config of a command: the file (or the built-in defaults), then the shorthands, then the
/// --terrain-file paths (taken whole: a comma in a path is part of it), then --set, in that order;
/// relative terrain paths made absolute (from the working directory); validated.
/// Errors of the command line are collected: every bad shorthand and --set is named, not just the
/// first (a bad config file is reported first, with all its errors).
Config build_config(const std::string& file, const std::vector<Shorthand>& shorthands,
                    const std::vector<std::string>& sets, const std::vector<std::string>& terrain_files = {});
/// The same from the shared options.
Config build_config(const std::string& file, const ConfigArgs& args,
                    const std::vector<std::string>& terrain_files = {});

/// A CLI11 check for an option whose value may not be empty: `--terrains ""` is bad usage (exit 2,
/// "--terrains: empty value"), not a silent default.
CLI::Validator non_empty();

/// CLI11's ExistingFile without its "FILE" tag, so that --help shows the option's type once.
CLI::Validator existing_file();

}  // namespace hop
