// cmd_report.cpp: `hopbench report` — re-evaluate a batch and rewrite its summaries and page; or a
// partial page of an unfinished batch.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"

namespace hop {

Subcommand add_report_command(CLI::App& app) {
  struct Args {
    std::string dir;
    ConfigArgs cfg;  // --set (app/cli_common.cpp): only the keys that read the runs
    ReportDirOptions opt;
  };
  auto a = std::make_shared<Args>();
  CLI::App* repo = app.add_subcommand(
      "report", "rewrite summary.csv, comparisons.csv and report.html from the run files (a partial page of an "
                "unfinished batch)");
  repo->add_option("DIR", a->dir, "batch directory")->type_name("DIR")->required();
  repo->add_option("--out", a->opt.out_file,
                   "write the page here (default DIR/report.html; DIR/report-partial.html for an unfinished batch)")
      ->type_name("FILE")
      ->check(non_empty());
  repo->add_option("--strobes", a->opt.strobes, "sample runs re-simulated for strobe pictures (default 6; 0 = none)")
      ->check(CLI::Range(0, 100));
  add_set_option(*repo, a->cfg);
  return {repo, [a] {
            a->opt.sets = a->cfg.sets;
            return report_dir(a->dir, a->opt);
          }};
}

}  // namespace hop
