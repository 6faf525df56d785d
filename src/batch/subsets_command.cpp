// subsets_command.cpp: `hopbench subsets DIR` — reads a finished batch's CSVs and terrain profiles,
// writes subsets.csv (eval/subsets.h).
#include "batch/subsets_command.h"

#include <cstdio>
#include <set>
#include <stdexcept>

#include "batch/output.h"
#include "eval/csv.h"
#include "terrain/terrain_io.h"
#include "util/errors.h"
#include "util/files.h"

namespace hop {

SubsetInput read_subset_input(const std::string& dir) {
  if (path_kind(dir + "/journal.log") == PathKind::regular)
    throw UsageError(dir + ": an unfinished batch (journal.log): finish it (run --resume) first");
  for (const char* f : {"runs.csv", "strides.csv", "events.csv"})
    if (path_kind(dir + "/" + f) != PathKind::regular)
      throw UsageError(dir + "/" + f + ": missing (not a finished hopbench batch)");
  SubsetInput in;
  try {
    in.runs = read_runs_csv(dir + "/runs.csv");
    in.strides = read_strides_csv(dir + "/strides.csv");
    in.events = read_events_csv(dir + "/events.csv");
  } catch (const CsvError& e) {
    throw UsageError(e.what());
  }
  std::set<int> used;
  for (const RunRow& r : in.runs) used.insert(r.terrain);
  for (int i : used) {
    const std::string path = dir + "/terrains/" + terrain_file_name(i);
    if (path_kind(path) != PathKind::regular)
      throw UsageError(path + ": missing (runs.csv has runs on terrain " + std::to_string(i) + ")");
    try {
      in.terrains.emplace(i, read_terrain_file(path, i));
    } catch (const TerrainFileError& e) {
      throw UsageError(e.what());
    }
  }
  return in;
}

std::string subsets_csv(const std::string& dir) {
  std::string csv = subsets_csv_header();
  for (const SubsetRow& r : subset_statistics(read_subset_input(dir))) csv += format_csv(r);
  return csv;
}

int subsets_command(const std::string& dir, const std::string& out_file) {
  if (path_kind(dir) != PathKind::directory) throw UsageError(dir + ": not a batch directory (no such folder)");
  // an --out named by the user is checked before anything is read or written
  const std::string target = out_file.empty() ? "" : output_file_beside_batches("--out", out_file);
  if (out_file.empty()) {
    (void)inspect_output_dir(dir);  // a link or fifo named subsets.csv is refused, not written through
    require_writable_dir(dir, "subsets");
  }
  const std::string csv = subsets_csv(dir);
  const std::string where = target.empty() ? dir + "/subsets.csv" : target;
  if (target.empty())
    write_file_atomic(where, csv);
  else
    write_output_file(target, csv);
  std::printf("hopbench: subsets of %s -> %s\n", dir.c_str(), where.c_str());
  return 0;
}

}  // namespace hop
