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

/// A shorthand option for a config key: `--terrains 100` sets batch.terrains (messages name the option).
struct Shorthand {
  std::string option, key, value;
};

/// The config of a command: the file (or the built-in defaults), then the shorthands, then the
/// --terrain-file paths (taken whole: a comma in a path is part of it), then --set, in that order;
/// relative terrain paths made absolute (from the working directory); validated.
Config build_config(const std::string& file, const std::vector<Shorthand>& shorthands,
                    const std::vector<std::string>& sets, const std::vector<std::string>& terrain_files = {});

/// A CLI11 check for an option whose value may not be empty: `--terrains ""` is bad usage (exit 2,
/// "--terrains: empty value"), not a silent default.
CLI::Validator non_empty();

}  // namespace hop
