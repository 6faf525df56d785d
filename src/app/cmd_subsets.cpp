// cmd_subsets.cpp: `hopbench subsets` — statistics over subsets of a finished batch (subsets.csv).
#include <memory>

#include "app/commands.h"
#include "batch/subsets_command.h"

namespace hop {

Subcommand add_subsets_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "subsets", "statistics over subsets of a finished batch: falls on climbs, strides by slope, errors and slips "
                 "at crests, paired differences (DIR/subsets.csv)");
  sub->add_option("DIR", *dir, "batch directory")->type_name("DIR")->required()->check(non_empty());
  sub->add_option("--out", *out, "write the table here instead of DIR/subsets.csv")
      ->type_name("FILE")
      ->check(non_empty());
  return {sub, [dir, out] { return subsets_command(*dir, *out); }};
}

}  // namespace hop
