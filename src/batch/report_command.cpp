// report_command.cpp: `hopbench report` — re-evaluate a batch's stride metrics, rewrite its summaries
// and its report.
#include <map>
#include <tuple>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "eval/csv.h"
#include "eval/evaluate.h"
#include "util/files.h"
#include "util/hash.h"

namespace hop {

int report_dir(const std::string& dir) {
  if (!file_exists(dir + "/runs.csv")) throw UsageError(dir + "/runs.csv: missing (not a finished batch?)");
  DirLock lock(dir);  // no other hopbench writes the batch meanwhile (a run resuming it, a merge reading it)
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
  // the manifest records the bytes of runs.csv (merge checks a shard against it)
  const std::string manifest_path = dir + "/manifest.json";
  if (path_kind(manifest_path) == PathKind::regular) {
    nlohmann::ordered_json m = nlohmann::ordered_json::parse(read_file(manifest_path), nullptr, false);
    if (m.is_object() && m.contains("files") && m["files"].is_object()) {
      m["files"]["runs.csv"] = fnv1a_hex(out);
      write_file_atomic(manifest_path, m.dump(2) + "\n");
    }
  }
  write_summaries(dir, cfg.eval.alpha);
  write_report(dir);
  return 0;
}

}  // namespace hop
