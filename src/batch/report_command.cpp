// report_command.cpp: `hopbench report` — re-evaluate a batch's stride metrics, rewrite its summaries
// and its report.
#include <map>
#include <tuple>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "eval/csv.h"
#include "eval/evaluate.h"
#include "util/files.h"

namespace hop {

int report_dir(const std::string& dir) {
  if (!file_exists(dir + "/runs.csv")) throw UsageError(dir + "/runs.csv: missing (not a finished batch?)");
  Config cfg = load_dir_config(dir);
  std::vector<RunRow> runs;
  std::vector<StrideRow> strides;
  try {
    runs = read_runs_csv(dir + "/runs.csv");
    strides = read_strides_csv(dir + "/strides.csv");
  } catch (const CsvError& e) {
    throw UsageError(e.what());
  }
  // re-evaluate the stride metrics with the [eval] of DIR/config.toml
  std::map<std::tuple<int, std::string, std::string>, std::vector<StrideRow>> by_run;
  for (const StrideRow& s : strides) by_run[{s.terrain, s.foot, s.variant}].push_back(s);
  std::string out = runs_csv_header();
  for (RunRow& r : runs) {
    recompute_stride_metrics(r, by_run[{r.terrain, r.foot, r.variant}], cfg.eval);
    out += format_csv(r);
  }
  write_file_atomic(dir + "/runs.csv", out);
  write_summaries(dir, cfg.eval.alpha);
  write_report(dir);
  return 0;
}

}  // namespace hop
