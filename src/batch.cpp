// batch.cpp: `hopbench run` — plan, parallel runs, journal, final assembly, manifest.
#include "batch.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <sstream>

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "eval/csv.h"
#include "eval/evaluate.h"
#include "eval/summary.h"
#include "batch_files.h"
#include "output.h"
#include "report_html.h"
#include "simulation.h"
#include "terrain/generator.h"
#include "terrain/terrain_io.h"
#include "version.h"

namespace hop {

// --- plan -------------------------------------------------------------------------------------

Shard parse_shard(const std::string& s) {
  // from_chars, not sscanf("%d"): an out-of-range number is an error, not undefined behaviour
  int k = 0, n = 0;
  auto number = [&s](std::size_t a, std::size_t b, int& out) {
    auto r = std::from_chars(s.data() + a, s.data() + b, out);
    return b > a && r.ec == std::errc() && r.ptr == s.data() + b;
  };
  std::size_t slash = s.find('/');
  if (slash == std::string::npos || !number(0, slash, k) || !number(slash + 1, s.size(), n))
    throw UsageError("--shard '" + s + "': expected K/N, e.g. 1/4");
  if (n < 1 || k < 1 || k > n)
    throw UsageError("--shard '" + s + "': impossible shard (need 1 <= K <= N)");
  return {k, n};
}

BatchPlan::RunId BatchPlan::decode(std::int64_t run) const {
  const std::int64_t nv = static_cast<std::int64_t>(variant_configs.size());
  const std::int64_t nf = static_cast<std::int64_t>(feet.size());
  RunId id;
  id.variant = static_cast<int>(run % nv);
  id.foot = static_cast<int>((run / nv) % nf);
  id.terrain = static_cast<int>(run / (nv * nf));
  return id;
}

Terrain BatchPlan::terrain(int i) const {
  if (from_files) return read_terrain_file(config.batch.terrain_files[static_cast<std::size_t>(i)], i);
  return generate_terrain(config.terrain, config.batch.seed, i);
}

BatchPlan make_plan(const Config& cfg) {
  BatchPlan p;
  p.config = cfg;
  try {
    validate(cfg, "config");
    validate_terrain_params(cfg.terrain);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("config: [terrain]: ") + e.what());
  }
  p.feet = cfg.batch.feet;
  std::sort(p.feet.begin(), p.feet.end());
  for (const Variant& v : cfg.variants) p.variant_configs.push_back(resolve_variant(cfg, v));
  p.from_files = !cfg.batch.terrain_files.empty();
  p.terrain_count = p.from_files ? static_cast<int>(cfg.batch.terrain_files.size()) : cfg.batch.terrains;
  if (p.from_files) {
    // every user file is read and checked before anything is written
    for (int i = 0; i < p.terrain_count; ++i) {
      try {
        (void)p.terrain(i);
      } catch (const TerrainFileError& e) {
        throw UsageError(e.what());
      }
    }
  }
  return p;
}

std::uint64_t run_seed(std::uint64_t batch_seed, int terrain, char foot, const std::string& variant) {
  std::string key = std::to_string(batch_seed) + "/" + std::to_string(terrain) + "/" + foot + "/" + variant;
  std::uint64_t h = fnv1a(key);
  // splitmix64 finaliser spreads the bits
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  h ^= h >> 31;
  return h;
}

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

// --- progress ---------------------------------------------------------------------------------

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  long t = std::lround(s);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

class Progress {
 public:
  Progress(ProgressMode mode, std::int64_t total, std::int64_t already)
      : total_(total), done_(already), start_done_(already) {
    bool tty = isatty(STDERR_FILENO);
    live_ = mode == ProgressMode::always || (mode == ProgressMode::automatic && tty);
    plain_ = mode == ProgressMode::automatic && !tty;
    live_tty_ = tty;
    start_ = last_ = std::chrono::steady_clock::now();
  }
  void tick(bool fell) {
    std::lock_guard<std::mutex> lock(m_);
    ++done_;
    if (fell) ++falls_;
    auto now = std::chrono::steady_clock::now();
    double since = std::chrono::duration<double>(now - last_).count();
    if ((live_ && since >= 0.25) || (plain_ && since >= 10.0) || (live_ && done_ == total_)) {
      last_ = now;
      print(now);
    }
  }
  void finish() {
    std::lock_guard<std::mutex> lock(m_);
    if (live_ && live_tty_) std::fputc('\n', stderr);
  }

 private:
  void print(std::chrono::steady_clock::time_point now) {
    double el = std::chrono::duration<double>(now - start_).count();
    double rate = el > 0 ? static_cast<double>(done_ - start_done_) / el : 0;
    double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : NAN;
    std::fprintf(stderr, "%s%lld/%lld runs, %.2f runs/s, %lld falls, ETA %s%s",
                 live_ && live_tty_ ? "\r\033[K" : "", static_cast<long long>(done_),
                 static_cast<long long>(total_), rate, static_cast<long long>(falls_),
                 format_duration(eta).c_str(), live_ && live_tty_ ? "" : "\n");
    std::fflush(stderr);
  }
  std::mutex m_;
  std::int64_t total_, done_, start_done_, falls_ = 0;
  bool live_, plain_, live_tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

// --- one run ----------------------------------------------------------------------------------

struct RunOutput {
  JournalEntry entry;
  bool fell = false;
  bool failed = false;  // sim_error
  double sim_time = 0;
  std::int64_t steps = 0;
};

RunOutput execute_run(const BatchPlan& plan, const Terrain& terrain, const BatchPlan::RunId& id) {
  const Config& cfg = plan.variant_configs[static_cast<std::size_t>(id.variant)];
  const std::string& variant = cfg.variants.front().name;
  const char foot = plan.feet[static_cast<std::size_t>(id.foot)][0];
  RunOptions ro;
  ro.seed = run_seed(cfg.batch.seed, id.terrain, foot, variant);
  RunRecord rec;
  try {
    rec = simulate_run(terrain, foot, cfg, variant, ro).record;
  } catch (const std::exception& e) {
    // a failure of one run is a recorded outcome, never the end of the batch
    rec = RunRecord{};
    rec.terrain = terrain.index;
    rec.terrain_class = terrain.terrain_class;
    rec.foot = foot;
    rec.variant = variant;
    rec.dt = cfg.sim.dt;
    rec.end.outcome = Outcome::sim_error;
    rec.end.cause = FallCause::sim_error;
    rec.end.message = std::string("exception: ") + e.what();
  }
  RunEvaluation ev = evaluate_run(rec, terrain, cfg.eval);
  RunOutput out;
  out.entry.runs_line = format_csv(ev.run);
  for (const StrideRow& s : ev.strides) out.entry.stride_lines.push_back(format_csv(s));
  for (const EventRow& e : ev.events) out.entry.event_lines.push_back(format_csv(e));
  out.fell = rec.end.outcome == Outcome::fell || rec.end.outcome == Outcome::stalled;
  out.failed = rec.end.outcome == Outcome::sim_error;
  out.sim_time = rec.end.sim_time_s;
  out.steps = static_cast<std::int64_t>(rec.samples.size());
  return out;
}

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

}  // namespace

// --- terrains ---------------------------------------------------------------------------------

std::string write_terrains(const BatchPlan& plan, const std::string& dir, bool write) {
  std::uint64_t h = 1469598103934665603ull;
  std::string table = terrains_csv_header();
  if (write) make_dirs(dir + "/terrains");
  for (int i = 0; i < plan.terrain_count; ++i) {
    Terrain t = plan.terrain(i);
    std::ostringstream seg, obs;
    write_segments_csv(t, seg);
    write_obstacles_csv(t, obs);
    h = fnv1a(seg.str(), h);
    h = fnv1a(obs.str(), h);
    table += terrains_csv_row(t);
    if (write) {
      std::string base = dir + "/terrains/" + terrain_file_name(i);
      write_file_atomic(base, seg.str());
      if (!t.obstacles.empty())
        write_file_atomic(base.substr(0, base.size() - 4) + ".obstacles.csv", obs.str());
    }
  }
  h = fnv1a(table, h);
  if (write) write_file_atomic(dir + "/terrains.csv", table);
  return hex64(h);
}

nlohmann::ordered_json manifest_head(const Config& cfg, const std::string& config_hash,
                                     const std::string& terrain_set_hash, const nlohmann::json& threads,
                                     const std::string& shard) {
  nlohmann::ordered_json m;
  m["version"] = HOPBENCH_VERSION;
  m["git_commit"] = HOPBENCH_GIT_COMMIT;
  m["config_hash"] = config_hash;
  m["terrain_set_hash"] = terrain_set_hash;
  m["seed"] = cfg.batch.seed;
  m["threads"] = threads;
  m["shard"] = shard;
  return m;
}

std::vector<RunRow> write_summaries(const std::string& dir, double alpha) {
  std::vector<RunRow> runs = read_runs_csv(dir + "/runs.csv");
  std::string s = summary_csv_header();
  for (const SummaryRow& r : summarize(runs)) s += format_csv(r);
  write_file_atomic(dir + "/summary.csv", s);
  std::string c = comparisons_csv_header();
  for (const ComparisonRow& r : compare_pairs(runs, alpha)) c += format_csv(r);
  write_file_atomic(dir + "/comparisons.csv", c);
  return runs;
}

// --- run --------------------------------------------------------------------------------------

int run_batch(const Config& cfg_in, const BatchOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  const std::time_t start_time = std::time(nullptr);

  // everything that can be wrong with the input is found before anything is written
  BatchPlan plan = make_plan(cfg_in);
  const Config& cfg = plan.config;
  const std::string dir = opt.out_dir;
  const std::string hash = config_hash(cfg);
  OutDirMode mode = opt.resume ? OutDirMode::resume : opt.force ? OutDirMode::force : OutDirMode::fresh;
  if (opt.resume && file_exists(dir + "/manifest.json")) {
    // resume only the same batch
    nlohmann::json m = nlohmann::json::parse(read_file(dir + "/manifest.json"), nullptr, false);
    if (m.is_discarded() || !m.contains("config_hash"))
      throw UsageError(dir + "/manifest.json: unreadable; cannot resume");
    if (m["config_hash"] != hash)
      throw UsageError("--resume: the config differs from the batch in " + dir +
                       " (run 'hopbench run " + dir + "/config.toml --out " + dir + " --resume')");
    if (m.value("shard", std::string("1/1")) != opt.shard.str())
      throw UsageError("--resume: " + dir + " holds shard " + m.value("shard", std::string("?")) +
                       ", not " + opt.shard.str());
    if (m.value("complete", false)) {
      // stopped between the manifest and the end: finish the tidying
      std::remove((dir + "/journal.log").c_str());
      if (!file_exists(dir + "/report.html")) write_report_html(dir);
      std::fprintf(stderr, "hopbench: %s is complete; nothing to resume\n", dir.c_str());
      return 0;
    }
  }
  prepare_output_dir(dir, mode);

  int threads = opt.threads > 0 ? opt.threads : cfg.batch.threads > 0 ? cfg.batch.threads : omp_get_num_procs();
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
  std::atomic<std::int64_t> failed{0}, done_now{0}, steps{0};
  std::atomic<long long> sim_ms{0};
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
        if (out.failed) ++failed;
        ++done_now;
        steps += out.steps;
        sim_ms += std::llround(out.sim_time * 1000.0);
        progress.tick(out.fell);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (io_error.empty()) io_error = e.what();
      }
    }
  }
  progress.finish();
  if (!io_error.empty()) throw RuntimeFailure(io_error);

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  manifest["end_time"] = iso_time(std::time(nullptr));
  manifest["wall_seconds"] = wall;
  manifest["cpu_seconds"] = cpu_seconds() - cpu_start;
  manifest["simulated_seconds"] = static_cast<double>(sim_ms.load()) / 1000.0;
  manifest["physics_steps"] = steps.load();
  manifest["steps_per_second"] = wall > 0 ? static_cast<double>(steps.load()) / wall : 0.0;
  manifest["runs_in_shard"] = shard_runs.size();
  manifest["runs_this_invocation"] = done_now.load();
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

  // assemble the sorted CSVs from the journal (run index order = (terrain, foot, variant) order)
  {
    AtomicFileWriter runs(dir + "/runs.csv"), strides(dir + "/strides.csv"), events(dir + "/events.csv");
    runs.write(runs_csv_header());
    strides.write(strides_csv_header());
    events.write(events_csv_header());
    for (std::int64_t r : shard_runs) {
      JournalEntry e = journal.read(r);
      runs.write(e.runs_line);
      for (const auto& l : e.stride_lines) strides.write(l);
      for (const auto& l : e.event_lines) events.write(l);
    }
    strides.commit();
    events.commit();
    runs.commit();
  }
  const std::vector<RunRow> rows = write_summaries(dir, cfg.eval.alpha);
  manifest["runs_done"] = shard_runs.size();
  manifest["runs_failed_this_invocation"] = failed.load();
  manifest["complete"] = true;
  write_file_atomic(dir + "/manifest.json", manifest.dump(2) + "\n");
  std::remove(journal.path().c_str());  // the CSVs hold everything now
  write_report_html(dir);  // after the manifest, so the page shows the batch's final facts

  // one-line summary on stderr: runs, falls by foot, wall time
  std::string by_foot;
  std::int64_t errors = 0;
  for (const std::string& f : plan.feet) {
    int n = 0, falls = 0;
    for (const RunRow& r : rows)
      if (r.foot == f) {
        ++n;
        falls += (r.outcome == "fell" || r.outcome == "stalled") ? 1 : 0;
      }
    by_foot += " " + f + " " + std::to_string(falls) + "/" + std::to_string(n);
  }
  for (const RunRow& r : rows) errors += r.outcome == "sim_error" ? 1 : 0;
  std::fprintf(stderr, "hopbench: %zu runs (%lld sim_error), falls by foot:%s, %.1f s wall -> %s\n",
               rows.size(), static_cast<long long>(errors), by_foot.c_str(), wall, dir.c_str());
  return errors == static_cast<std::int64_t>(rows.size()) && !rows.empty() ? 3 : 0;
}

}  // namespace hop
