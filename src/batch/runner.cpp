// runner.cpp: `hopbench run` — resume checks, parallel runs into the journal, final assembly,
// manifest and report.
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <mutex>

#include <omp.h>
#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "batch/output.h"
#include "batch/progress.h"
#include "eval/csv.h"
#include "eval/evaluate.h"
#include "eval/summary.h"

namespace hop {

namespace {

// --- signals ----------------------------------------------------------------------------------

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

struct SignalScope {
  struct sigaction old_int {}, old_term {};
  SignalScope() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~SignalScope() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
};

// --- clocks -----------------------------------------------------------------------------------

std::string iso_time(std::time_t t) {
  char buf[32];
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}

// --- one run ----------------------------------------------------------------------------------

struct RunOutput {
  JournalEntry entry;
  Outcome outcome = Outcome::completed;
  double sim_time = 0;
  std::int64_t steps = 0;
};

RunOutput execute_run(const BatchPlan& plan, const Terrain& terrain, const BatchPlan::RunId& id) {
  const Config& cfg = plan.variant_configs[static_cast<std::size_t>(id.variant)];
  const SimSetup setup = plan.setup(id);
  RunRecord rec;
  try {
    rec = simulate_run(terrain, setup).record;
  } catch (const std::exception& e) {
    // a failure of one run is a recorded outcome, never the end of the batch
    rec = sim_error_record(terrain.index, terrain.terrain_class, setup.foot, setup.variant, setup.sim.dt,
                           std::string("exception: ") + e.what());
  }
  RunEvaluation ev = evaluate_run(rec, terrain, cfg.eval);
  RunOutput out;
  out.entry.runs_line = format_csv(ev.run);
  for (const StrideRow& s : ev.strides) out.entry.stride_lines.push_back(format_csv(s));
  for (const EventRow& e : ev.events) out.entry.event_lines.push_back(format_csv(e));
  out.outcome = rec.end.outcome;
  out.sim_time = rec.end.sim_time_s;
  out.steps = static_cast<std::int64_t>(rec.samples.size());
  return out;
}

bool counts_as_fall(Outcome o) { return o == Outcome::fell || o == Outcome::stalled; }

// --- the stages of a batch --------------------------------------------------------------------

/// --resume of a finished or foreign batch: the same config and shard only. Returns true when the
/// batch in `dir` is already complete (then it finishes the tidying).
bool check_resume(const std::string& dir, const std::string& hash, const BatchOptions& opt) {
  if (!opt.resume || !file_exists(dir + "/manifest.json")) return false;
  nlohmann::json m = nlohmann::json::parse(read_file(dir + "/manifest.json"), nullptr, false);
  if (m.is_discarded() || !m.contains("config_hash"))
    throw UsageError(dir + "/manifest.json: unreadable; cannot resume");
  if (m["config_hash"] != hash)
    throw UsageError("--resume: the config differs from the batch in " + dir + " (run 'hopbench run " + dir +
                     "/config.toml --out " + dir + " --resume')");
  if (m.value("shard", std::string("1/1")) != opt.shard.str())
    throw UsageError("--resume: " + dir + " holds shard " + m.value("shard", std::string("?")) + ", not " +
                     opt.shard.str());
  if (!m.value("complete", false)) return false;
  // stopped between the manifest and the end: finish the tidying
  std::remove((dir + "/journal.log").c_str());
  if (!file_exists(dir + "/report.html")) write_report(dir);
  std::fprintf(stderr, "hopbench: %s is complete; nothing to resume\n", dir.c_str());
  return true;
}

/// terrains, the resolved config and a first manifest ("complete": false).
nlohmann::ordered_json start_batch_files(const BatchPlan& plan, const std::string& dir, const std::string& hash,
                                         int threads, const BatchOptions& opt, std::time_t start_time) {
  const Config& cfg = plan.config;
  std::string terrain_hash = write_terrains(plan, dir, true);
  write_file_atomic(dir + "/config.toml",
                    "# hopbench resolved config: `hopbench run DIR/config.toml` reproduces this batch\n" +
                        to_toml(cfg, true));
  nlohmann::ordered_json manifest = manifest_head(cfg, hash, terrain_hash, threads, opt.shard.str());
  manifest["start_time"] = iso_time(start_time);
  manifest["end_time"] = nullptr;
  manifest["wall_seconds"] = 0.0;
  manifest["cpu_seconds"] = 0.0;
  manifest["simulated_seconds"] = 0.0;
  manifest["physics_steps"] = 0;
  manifest["steps_per_second"] = 0.0;
  manifest["runs_total"] = plan.run_count();
  manifest["complete"] = false;
  manifest["command"] = opt.command_line;
  write_file_atomic(dir + "/manifest.json", manifest.dump(2) + "\n");
  return manifest;
}

struct RunTotals {
  std::atomic<std::int64_t> failed{0}, done_now{0}, steps{0};
  std::atomic<long long> sim_ms{0};
};

/// Every run of `todo` in parallel, each journalled as it finishes. Throws RuntimeFailure on I/O.
void run_parallel(const BatchPlan& plan, const std::vector<std::int64_t>& todo, int threads, Journal& journal,
                  Progress& progress, RunTotals& totals) {
  std::mutex error_mutex;
  std::string io_error;
#pragma omp parallel num_threads(threads)
  {
    ode_init_thread();
    // consecutive runs share a terrain; keep the last one per thread
    int cached = -1;
    Terrain terrain;
#pragma omp for schedule(dynamic, 1)
    for (std::size_t j = 0; j < todo.size(); ++j) {
      if (g_stop_signal) continue;
      {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!io_error.empty()) continue;
      }
      BatchPlan::RunId id = plan.decode(todo[j]);
      try {
        if (id.terrain != cached) {
          terrain = plan.terrain(id.terrain);
          cached = id.terrain;
        }
        RunOutput out = execute_run(plan, terrain, id);
        journal.append(todo[j], out.entry);
        if (out.outcome == Outcome::sim_error) ++totals.failed;
        ++totals.done_now;
        totals.steps += out.steps;
        totals.sim_ms += std::llround(out.sim_time * 1000.0);
        progress.tick(counts_as_fall(out.outcome));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (io_error.empty()) io_error = e.what();
      }
    }
  }
  if (!io_error.empty()) throw RuntimeFailure(io_error);
}

/// The sorted CSVs from the journal (run index order = (terrain, foot, variant) order).
void assemble_csvs(const std::string& dir, const Journal& journal, const std::vector<std::int64_t>& runs_of_shard) {
  AtomicFileWriter runs(dir + "/runs.csv"), strides(dir + "/strides.csv"), events(dir + "/events.csv");
  runs.write(runs_csv_header());
  strides.write(strides_csv_header());
  events.write(events_csv_header());
  for (std::int64_t r : runs_of_shard) {
    JournalEntry e = journal.read(r);
    runs.write(e.runs_line);
    for (const auto& l : e.stride_lines) strides.write(l);
    for (const auto& l : e.event_lines) events.write(l);
  }
  strides.commit();
  events.commit();
  runs.commit();
}

/// One line on stderr: runs, falls by foot, wall time. Returns the exit status (3 when every run failed).
int print_summary(const BatchPlan& plan, const std::vector<RunRow>& rows, double wall, const std::string& dir) {
  std::string by_foot;
  std::int64_t errors = 0;
  for (const std::string& f : plan.feet) {
    int n = 0, falls = 0;
    for (const RunRow& r : rows)
      if (r.foot == f) {
        ++n;
        falls += is_fall(r) ? 1 : 0;
      }
    by_foot += " " + f + " " + std::to_string(falls) + "/" + std::to_string(n);
  }
  for (const RunRow& r : rows) errors += is_sim_error(r) ? 1 : 0;
  std::fprintf(stderr, "hopbench: %zu runs (%lld sim_error), falls by foot:%s, %.1f s wall -> %s\n", rows.size(),
               static_cast<long long>(errors), by_foot.c_str(), wall, dir.c_str());
  return errors == static_cast<std::int64_t>(rows.size()) && !rows.empty() ? 3 : 0;
}

}  // namespace

// --- run --------------------------------------------------------------------------------------

int run_batch(const Config& cfg_in, const BatchOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  const std::time_t start_time = std::time(nullptr);

  // everything that can be wrong with the input is found before anything is written
  const BatchPlan plan = make_plan(cfg_in);
  const std::string& dir = opt.out_dir;
  const std::string hash = config_hash(plan.config);
  if (check_resume(dir, hash, opt)) return 0;
  prepare_output_dir(dir, opt.resume ? OutDirMode::resume : opt.force ? OutDirMode::force : OutDirMode::fresh);
  const int threads = opt.threads > 0           ? opt.threads
                      : plan.config.batch.threads > 0 ? plan.config.batch.threads
                                                      : omp_get_num_procs();
  nlohmann::ordered_json manifest = start_batch_files(plan, dir, hash, threads, opt, start_time);

  // the runs of this shard that the journal does not hold yet
  Journal journal(dir + "/journal.log");
  std::vector<std::int64_t> shard_runs, todo;
  for (std::int64_t r = 0; r < plan.run_count(); ++r)
    if (opt.shard.contains(r)) {
      shard_runs.push_back(r);
      if (!journal.has(r)) todo.push_back(r);
    }

  ode_init_process();
  SignalScope signals;
  Progress progress(opt.progress, static_cast<std::int64_t>(shard_runs.size()),
                    static_cast<std::int64_t>(shard_runs.size() - todo.size()));
  RunTotals totals;
  run_parallel(plan, todo, threads, journal, progress, totals);
  progress.finish();

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  manifest["end_time"] = iso_time(std::time(nullptr));
  manifest["wall_seconds"] = wall;
  manifest["cpu_seconds"] = cpu_seconds() - cpu_start;
  manifest["simulated_seconds"] = static_cast<double>(totals.sim_ms.load()) / 1000.0;
  manifest["physics_steps"] = totals.steps.load();
  manifest["steps_per_second"] = wall > 0 ? static_cast<double>(totals.steps.load()) / wall : 0.0;
  manifest["runs_in_shard"] = shard_runs.size();
  manifest["runs_this_invocation"] = totals.done_now.load();
  manifest["peak_rss_mb"] = peak_rss_mb();

  std::vector<std::int64_t> done = journal.done();
  if (g_stop_signal || done.size() < shard_runs.size()) {
    manifest["runs_done"] = done.size();
    write_file_atomic(dir + "/manifest.json", manifest.dump(2) + "\n");
    std::fprintf(stderr,
                 "hopbench: stopped with %zu of %zu runs done; finished runs are kept. Resume with:\n"
                 "  hopbench run %s/config.toml --out %s --resume%s\n",
                 done.size(), shard_runs.size(), dir.c_str(), dir.c_str(),
                 opt.shard.count > 1 ? (" --shard " + opt.shard.str()).c_str() : "");
    return g_stop_signal ? 128 + static_cast<int>(g_stop_signal) : 3;
  }

  assemble_csvs(dir, journal, shard_runs);
  const std::vector<RunRow> rows = write_summaries(dir, plan.config.eval.alpha);
  manifest["runs_done"] = shard_runs.size();
  manifest["runs_failed_this_invocation"] = totals.failed.load();
  manifest["complete"] = true;
  write_file_atomic(dir + "/manifest.json", manifest.dump(2) + "\n");
  std::remove(journal.path().c_str());  // the CSVs hold everything now
  write_report(dir);  // after the manifest, so the page shows the batch's final facts
  return print_summary(plan, rows, wall, dir);
}

}  // namespace hop
