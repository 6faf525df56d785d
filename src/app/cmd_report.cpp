// cmd_report.cpp: `hopbench report` — re-evaluate a batch and rewrite its summaries and page.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"

namespace hop {

Subcommand add_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* repo = app.add_subcommand("report", "rewrite summary.csv, comparisons.csv and report.html from the run files");
  repo->add_option("DIR", *dir, "batch directory")->required();
  return {repo, [dir] { return report_dir(*dir); }};
}

}  // namespace hop
