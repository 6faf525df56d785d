// report_command.cpp: `hopbench report` — re-evaluate a finished batch's stride metrics and rewrite
// its summaries and report; or, for an unfinished batch (running, or stopped), a page of the runs
// done so far, marked partial.
#include <stdlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <tuple>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "batch/output.h"
#include "batch/subsets_command.h"
#include "batch/verify.h"
#include "eval/csv.h"
#include "eval/evaluate.h"
#include "util/files.h"
#include "util/signals.h"

namespace hop {

namespace {

/// A scratch folder, removed with everything in it at the end of the scope.
class ScratchDir {
 public:
  ScratchDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/hopbench-report-XXXXXX";
    if (!mkdtemp(tmpl.data())) throw RuntimeFailure(tmpl + ": cannot create a scratch folder: " + errno_text());
    path_ = tmpl;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// "running" when another hopbench holds the folder's lock, else "stopped". The lock is only
// probed (taken shared and let go at once), never held: a batch being resumed meanwhile is not
// kept waiting by a report.
std::string batch_state(const std::string& dir) {
  try {
    DirLock probe(dir, DirLock::Mode::shared);
  } catch (const UsageError&) {
    return "running";
  }
  return "stopped";
}

// the page of a batch whose journal is still there (docs/report.md, "Partial report")
int partial_report(const std::string& dir, const ReportDirOptions& opt) {
  const std::string journal_path = dir + "/journal.log";
  const JournalHead head = read_journal_head(journal_path);
  if (head.version != kJournalVersion)
    throw UsageError(journal_path + ": not a journal this hopbench reads (format " + std::to_string(head.version) +
                     ")");
  if (head.kind != "run")
    throw UsageError(dir + ": an unfinished hopbench merge, not a batch: run the merge again, then report");
  const std::string target =
      output_file_beside_batches("--out", opt.out_file.empty() ? dir + "/report-partial.html" : opt.out_file);
  const std::string state = batch_state(dir);
  Config cfg = load_dir_config(dir);
  const Shard shard = parse_shard(head.shard);
  const BatchPlan plan = make_plan(cfg);
  const std::int64_t runs = plan.run_count();
  const std::int64_t total = static_cast<std::int64_t>(plan.shard_runs(shard).size());

  // a snapshot of the finished runs: the journal read as it is now, without writing to it
  Journal journal(journal_path, true);
  std::string runs_csv = runs_csv_header(), strides_csv = strides_csv_header();
  std::int64_t done = 0;
  for (std::int64_t i : journal.done()) {  // in run order: the order of the CSV rows
    if (i < 0 || i >= runs || !plan.in_shard(i, shard)) continue;
    JournalEntry e = journal.read(i);
    runs_csv += e.runs_line;
    for (const std::string& l : e.stride_lines) strides_csv += l;
    ++done;
  }
  if (done == 0)
    throw UsageError(dir + ": no run is finished yet (0 of " + std::to_string(total) + "); nothing to report");

  // the report reads a batch folder: a scratch one holding the snapshot, the config and the terrains
  ScratchDir scratch;
  write_file_atomic(scratch.path() + "/runs.csv", runs_csv);
  write_file_atomic(scratch.path() + "/strides.csv", strides_csv);
  write_file_atomic(scratch.path() + "/config.toml", read_file(dir + "/config.toml"));
  if (path_kind(dir + "/manifest.json") == PathKind::regular)  // the batch's start: its facts on the page
    write_file_atomic(scratch.path() + "/manifest.json", read_file(dir + "/manifest.json"));
  std::error_code ec;
  if (path_kind(dir + "/terrains") == PathKind::directory)
    std::filesystem::create_directory_symlink(std::filesystem::absolute(dir + "/terrains", ec),
                                              scratch.path() + "/terrains", ec);
  ReportData d;
  try {
    d = read_report_data(scratch.path());
  } catch (const CsvError& e) {
    throw UsageError(journal_path + ": " + e.what());
  }
  ReportOptions ro;
  ro.strobe_runs = opt.strobes;
  if (ro.strobe_runs > 0) d.strobes = strobe_pictures(scratch.path(), d.runs, ro);
  d.partial.done = done;
  d.partial.total = total;
  d.partial.state = state;
  write_output_file(target, report_html(d));
  std::printf("hopbench: partial report of %s (%lld of %lld runs done, the batch %s) -> %s\n", dir.c_str(),
              static_cast<long long>(done), static_cast<long long>(total),
              state == "running" ? "is running" : "was stopped", target.c_str());
  return 0;
}

// a finished batch is what its manifest claims before report rewrites it (an edited file is never
// blessed with a new hash); a hand-edited config.toml gets the way to re-read the batch instead
void require_reportable(const BatchCheck& check) {
  const std::string& dir = check.dir;
  require_verified(check, "report",
                   "nothing was written; 'hopbench verify " + dir + "' names the same problems" +
                       (check.config_differs ? "; to re-read the batch with other [eval] thresholds, restore config.toml "
                                              "and give them as 'hopbench report " + dir + " --set KEY=VALUE'"
                                            : ""));
}

// runs.csv with every run's stride metrics recomputed from its strides with `eval`
std::string reevaluated_runs_csv(std::vector<RunRow>& runs, const std::vector<StrideRow>& strides,
                                 const EvalParams& eval) {
  std::map<std::tuple<int, std::string, std::string>, std::vector<StrideRow>> by_run;
  for (const StrideRow& s : strides) by_run[{s.terrain, s.foot, s.variant}].push_back(s);
  std::string out = runs_csv_header();
  for (RunRow& r : runs) {
    recompute_stride_metrics(r, by_run[{r.terrain, r.foot, r.variant}], eval);
    out += format_csv(r);
  }
  return out;
}

// "eval.chaos_alpha 0.05 -> 0.01, …": the keys a re-read changed, with their values
std::string describe_changes(const Config& before, const Config& after) {
  std::string out;
  for (const std::string& key : changed_keys(before, after))
    out += (out.empty() ? "" : ", ") + key + " " + key_value_text(before, key) + " -> " + key_value_text(after, key);
  return out.empty() ? "unchanged" : out;
}

// the batch's config with the --set values of report, which may change only the keys that read
// the runs (KeyDef::rereads: the stride chaos, the statistics, the boundaries' reading); a key that
// changes what was simulated is refused, whatever name or form it was given in. Throws UsageError.
Config reread_config(const Config& cfg, const std::vector<std::string>& sets) {
  Config next = cfg;
  ConfigErrors errors;
  for (const std::string& s : sets) errors.attempt([&] { apply_setting(next, s, "--set " + s); });
  try {
    errors.throw_if_any();
    for (const std::string& key : changed_keys(cfg, next))
      if (!find_key(key)->rereads)
        errors.add("--set: " + key + " was applied while the runs were made, and report only re-reads what they " +
                   "wrote (another value needs a new batch: hopbench run DIR/config.toml --set " + key +
                   "=VALUE --out NEW)");
    if (!errors.empty()) {
      errors.add("report --set takes only the keys that read the runs: " + reading_key_list(""));
      errors.throw_if_any();
    }
    validate(next, "command line");
  } catch (const ConfigError& e) {
    throw UsageError(std::string("report: ") + e.what() + "\nnothing was written");
  }
  return next;
}

}  // namespace

int report_dir(const std::string& dir, const ReportDirOptions& opt) {
  if (opt.strobes < 0 || opt.strobes > 100)
    throw UsageError("--strobes " + std::to_string(opt.strobes) + ": must be 0..100");
  // a batch writes its journal first and removes it once every run is in the CSVs
  if (path_kind(dir + "/journal.log") == PathKind::regular) {
    if (!opt.sets.empty())
      throw UsageError("report --set: " + dir + " is an unfinished batch; --set re-reads a finished one (its page of "
                       "the runs so far: hopbench report " + dir + ")");
    return partial_report(dir, opt);
  }
  if (!file_exists(dir + "/runs.csv"))
    throw UsageError(dir + "/runs.csv: missing (not a finished batch, and no journal.log of an unfinished one)");
  // an --out named by the user is checked before anything is written
  const std::string page = opt.out_file.empty() ? "" : output_file_beside_batches("--out", opt.out_file);
  // a link, fifo or directory under one of the batch's own names: refused before anything is written
  (void)inspect_output_dir(dir);
  // report rewrites the batch's CSVs and page in the folder: a read-only one is bad input, as for run
  std::unique_ptr<DirLock> lock;  // no other hopbench writes the batch meanwhile (a run resuming it, a merge reading it)
  try {
    lock = std::make_unique<DirLock>(dir);
  } catch (const RuntimeFailure& e) {
    throw UsageError("report " + dir + ": not writable (" + e.what() + ")");
  }
  require_writable_dir(dir, "report");
  const Config recorded = load_dir_config(dir);
  const Config cfg = opt.sets.empty() ? recorded : reread_config(recorded, opt.sets);
  std::vector<RunRow> runs;
  std::vector<StrideRow> strides;
  try {
    runs = read_runs_csv(dir + "/runs.csv");
    strides = read_strides_csv(dir + "/strides.csv");
  } catch (const CsvError& e) {
    throw UsageError(e.what());
  }
  const BatchCheck check = verify_batch(dir);
  require_reportable(check);
  const std::string out = reevaluated_runs_csv(runs, strides, cfg.eval);
  // a subsets.csv written before is rewritten from the re-evaluated runs, never left stale
  const bool subsets = path_kind(dir + "/subsets.csv") == PathKind::regular;
  std::vector<std::string> rewritten = {"runs.csv", "summary.csv", "comparisons.csv", "boundaries.csv",
                                        "boundary_comparisons.csv"};
  if (subsets) rewritten.push_back("subsets.csv");
  {
    // config.toml, runs.csv and the manifest that vouches for them change together: a stop signal
    // between them would leave a batch that no check accepts, so it waits until all three are written
    const StopSignalsHeld held;
    // re-read with --set: config.toml says which values made the files (manifest.json its new hash)
    if (!opt.sets.empty()) write_file_atomic(dir + "/config.toml", batch_config_toml(cfg));
    write_file_atomic(dir + "/runs.csv", out);
    // the manifest records the config's hash, the bytes of runs.csv (merge checks a shard against
    // it) and the layouts
    restamp_manifest(check, cfg, rewritten);
  }
  write_summaries(dir, cfg);
  if (subsets) write_file_atomic(dir + "/subsets.csv", subsets_csv(dir));
  // the page, with --strobes sample runs re-simulated for its strobe pictures
  ReportOptions ro;
  ro.strobe_runs = opt.strobes;
  ReportData d = read_report_data(dir);
  if (ro.strobe_runs > 0) d.strobes = strobe_pictures(dir, d.runs, ro);
  const std::string html = report_html(d);
  if (page.empty())
    write_file_atomic(dir + "/report.html", html);
  else
    write_output_file(page, html);
  std::string names = opt.sets.empty() ? "" : "config.toml (" + describe_changes(recorded, cfg) + ")";
  for (const std::string& n : rewritten) names += (names.empty() ? "" : ", ") + n;
  std::printf("hopbench: report of %s (%zu runs): rewrote %s; page -> %s\n", dir.c_str(), runs.size(), names.c_str(),
              page.empty() ? (dir + "/report.html").c_str() : page.c_str());
  return 0;
}

}  // namespace hop
