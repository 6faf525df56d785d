// compare.cpp: `hopbench compare` — the regression verdict of a candidate batch against a baseline.
#include <cstdio>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "eval/csv.h"
#include "eval/regression.h"
#include "util/files.h"

namespace hop {

int compare_dirs(const std::string& baseline, const std::string& candidate, double alpha, double margin,
                 const std::string& out_csv) {
  if (!(alpha > 0 && alpha < 1)) throw UsageError("--alpha must be in (0, 1)");
  if (!(margin >= 0 && margin <= 1)) throw UsageError("--margin must be in [0, 1]");
  for (const std::string& d : {baseline, candidate})
    if (!file_exists(d + "/runs.csv")) throw UsageError(d + "/runs.csv: missing (not a finished batch?)");
  if (file_exists(baseline + "/manifest.json") && file_exists(candidate + "/manifest.json")) {
    auto a = read_manifest(baseline), b = read_manifest(candidate);
    if (a["terrain_set_hash"] != b["terrain_set_hash"])
      throw UsageError("compare: not comparable: the terrain sets differ (terrain_set_hash " +
                       a["terrain_set_hash"].get<std::string>() + " vs " +
                       b["terrain_set_hash"].get<std::string>() + ")");
  }
  RegressionReport rep;
  try {
    rep = compare_batches(read_runs_csv(baseline + "/runs.csv"), read_runs_csv(candidate + "/runs.csv"),
                          alpha, margin);
  } catch (const NotComparable& e) {
    throw UsageError(std::string("compare: not comparable: ") + e.what());
  } catch (const CsvError& e) {
    throw UsageError(e.what());
  }
  std::fputs(format_regression_table(rep).c_str(), stdout);
  if (!out_csv.empty()) {
    std::string s = regression_csv_header();
    for (const RegressionRow& r : rep.rows) s += format_csv(r);
    write_file_atomic(out_csv, s);
  }
  return rep.regression ? 1 : 0;
}

}  // namespace hop
