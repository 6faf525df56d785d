// tune.cpp: `hopbench tune` — per foot an NLopt search whose every evaluation is a batch of the
// training terrains, then the held-out comparison of the default against the tuned config.
#include "tune/tune.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>

#include <exception>

#include <omp.h>

#include "batch/progress.h"
#include "eval/summary.h"
#include "report/report_tune.h"
#include "sim/simulation.h"
#include "util/errors.h"
#include "util/files.h"

namespace hop {

namespace {

constexpr double kBoundMargin = 0.02;  // a best value this close to a bound (unit coordinate) is warned of
constexpr const char* kMarker = "tune-config.toml";

std::string g9(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::vector<Bound> bounds_of(const std::vector<TuneParameter>& params) {
  std::vector<Bound> b;
  for (const TuneParameter& p : params) b.push_back({p.lo, p.hi, p.log});
  return b;
}

std::vector<double> start_values(const Config& cfg, const std::vector<TuneParameter>& params) {
  Config c = cfg;
  std::vector<double> x;
  for (const TuneParameter& p : params) x.push_back(find_key(p.key)->real_field(c));
  return x;
}

// FOOT/evals/NNNN (the training batch of evaluation NNNN) or FOOT/tiebreak/NNNN (its tie-break batch)
std::string eval_dir(const std::string& out, const std::string& foot, int evaluation, const char* part = "evals") {
  char b[16];
  std::snprintf(b, sizeof b, "%04d", evaluation);
  return out + "/" + foot + "/" + part + "/" + b;
}

// the progress line of each evaluation, with the time of those run by this invocation for the ETA
class TuneProgress {
 public:
  explicit TuneProgress(int total) : total_(total) {}
  void done(const std::string& foot, int round, int budget, const Score& s, double best, bool ran) {
    ++done_;
    if (ran) ++ran_, seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count();
    last_ = std::chrono::steady_clock::now();
    const double each = ran_ ? seconds_ / ran_ : 0;
    std::fprintf(stderr, "hopbench tune: foot %s %d/%d (%d/%d): objective %.4f (falls %d/%d), best %.4f%s; ETA %s\n",
                 foot.c_str(), round, budget, done_, total_, s.objective, s.falls + s.sim_errors, s.runs, best,
                 ran ? (", " + g9(std::round(each * 10) / 10) + " s each").c_str() : " (done before)",
                 ran_ ? format_duration(each * (total_ - done_)).c_str() : "?");
  }
  void restart_clock() { last_ = std::chrono::steady_clock::now(); }

 private:
  int total_, done_ = 0, ran_ = 0;
  double seconds_ = 0;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// the folder's contents: new or empty; --resume: a tune of this config; --force: a tune's, replaced
void check_out_dir(const Config& cfg, const TuneOptions& opt) {
  namespace fs = std::filesystem;
  const std::string& dir = opt.out_dir;
  const std::string marker = dir + "/" + kMarker;
  const bool is_tune = path_kind(marker) == PathKind::regular;
  bool empty = true;
  if (path_kind(dir) == PathKind::directory)
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      empty = empty && e.path().filename() == DirLock::kFileName;  // the lock file (ours, or a killed tune's)
  if (!empty && !is_tune)
    throw UsageError("--out " + dir + ": directory is not empty and holds no hopbench tune (no " + kMarker +
                     "); give a new or empty folder");
  if (is_tune && opt.resume && config_hash(load_config(marker)) != config_hash(cfg))
    throw UsageError("--out " + dir + ": --resume: the tune there was started with another config (" + marker +
                     "); resume with 'hopbench tune " + marker + " --out " + dir + " --resume', or use --force");
  if (is_tune && !opt.resume && !opt.force)
    throw UsageError("--out " + dir + ": holds a hopbench tune; use --resume to finish it, or --force to replace it");
}

// the folder, locked for this tune (another tune, or a --resume, there meanwhile is refused) and
// checked under the lock; --force clears a tune's files; the resolved config written first
std::unique_ptr<DirLock> prepare_out_dir(const Config& cfg, const TuneOptions& opt) {
  namespace fs = std::filesystem;
  const std::string& dir = opt.out_dir;
  // a folder, or nothing yet: never "" (it would be the file system's root), a file, a fifo or a link
  if (dir.empty()) throw UsageError("--out: an empty path; give a new or empty folder");
  if (const PathKind k = path_kind(dir); k != PathKind::missing && k != PathKind::directory)
    throw UsageError("--out " + dir + ": " + path_kind_name(k) + ", not a folder; give a new or empty folder");
  const bool existed = path_kind(dir) == PathKind::directory;
  make_dirs(dir);
  std::unique_ptr<DirLock> lock;
  try {
    try {
      lock = std::make_unique<DirLock>(dir);
    } catch (const UsageError& e) {
      throw UsageError("--out " + dir + ": a hopbench tune is running there (" + e.what() + ")");
    }
    check_out_dir(cfg, opt);
  } catch (...) {
    lock.reset();
    std::error_code ec;
    if (!existed) fs::remove(dir, ec);  // only the folder this call made, and only while empty
    throw;
  }
  lock->remove_on_release(true);  // this tune writes here: also a lock file a killed tune left
  const std::string marker = dir + "/" + kMarker;
  if (path_kind(marker) == PathKind::regular && opt.force) {
    std::error_code ec;
    for (const std::string& f : cfg.tune.feet) fs::remove_all(dir + "/" + f);
    for (const char* f : {"tune.csv", "tiebreak.csv", "report.html", kMarker}) fs::remove(dir + "/" + f, ec);
  }
  if (path_kind(marker) != PathKind::regular)
    write_file_atomic(marker, "# hopbench tune: the resolved config; 'hopbench tune " + marker + " --out " + dir +
                                  " --resume' finishes it\n" + to_toml(cfg, true));
  return lock;
}

}  // namespace

std::string tune_csv(const Config& cfg, const std::vector<FootTune>& feet) {
  const std::vector<TuneParameter> all = tune_parameters(cfg);
  std::string out = "foot,round,candidate";
  for (const TuneParameter& p : all) out += "," + p.key;
  out += ",objective,falls,sim_errors,runs,distance_m,distance_share\n";
  char b[160];
  for (const FootTune& f : feet)
    for (const TuneRow& r : f.rows) {
      out += r.foot + "," + std::to_string(r.round) + "," + std::to_string(r.candidate);
      for (const TuneParameter& p : all) {
        out += ",";
        for (std::size_t i = 0; i < f.params.size(); ++i)
          if (f.params[i].key == p.key) out += g9(r.values[i]);
      }
      std::snprintf(b, sizeof b, ",%.6f,%d,%d,%d,%.3f,%.6f\n", r.score.objective, r.score.falls, r.score.sim_errors,
                    r.score.runs, r.score.distance_m, r.score.distance_share);
      out += b;
    }
  return out;
}

std::vector<std::string> bound_warnings(const std::string& foot, const std::vector<TuneParameter>& params,
                                        const std::vector<double>& values) {
  std::vector<std::string> w;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const TuneParameter& p = params[i];
    const double u = unit_of({p.lo, p.hi, p.log}, values[i]);
    if (u > kBoundMargin && u < 1 - kBoundMargin) continue;
    const bool low = u <= kBoundMargin;
    w.push_back("foot " + foot + ": " + p.key + " = " + g9(values[i]) + " is within 2 % of its " +
                (low ? "lower" : "upper") + " bound " + g9(low ? p.lo : p.hi) +
                " (the optimum may lie beyond it: widen the bound in tune.parameters)");
  }
  return w;
}

std::string tie_warning(const std::string& foot, const std::vector<TuneRow>& rows, std::size_t best) {
  const double y = rows.at(best).score.objective;
  const std::size_t same = tied_evaluations(rows, best).size();
  if (same < 2) return "";
  return "foot " + foot + ": " + std::to_string(same) + " of " + std::to_string(rows.size()) +
         " evaluations share the best objective " + g9(y) + ", the first at evaluation " + std::to_string(best + 1) +
         " (kept): the training terrains cannot tell them apart (more or harder ones in tune.terrains and the "
         "[terrain] ranges would, or a tie-break on other terrains: tune.tiebreak_terrains)";
}

void check_tune_config(const Config& cfg) {
  if (cfg.tune.population == 1)
    throw UsageError("tune: key 'tune.population' is 1: CMA-ES needs at least 2 candidates a round (0 for its default)");
  if (cfg.variants.size() != 1 || !cfg.variants.front().overrides.empty())
    throw UsageError("tune: the config has [[variants]]; a tune starts from one controller config (remove them, or "
                     "set their values in the sections)");
  if (cfg.tune.validation_seed == cfg.tune.terrain_seed)
    throw UsageError("tune: key 'tune.validation_seed' is tune.terrain_seed (" + std::to_string(cfg.tune.terrain_seed) +
                     "): the held-out terrains must not be the training terrains");
  if (cfg.tune.tiebreak_terrains > 0 &&
      (cfg.tune.tiebreak_seed == cfg.tune.terrain_seed || cfg.tune.tiebreak_seed == cfg.tune.validation_seed))
    throw UsageError("tune: key 'tune.tiebreak_seed' is " + std::to_string(cfg.tune.tiebreak_seed) + ", the seed of " +
                     (cfg.tune.tiebreak_seed == cfg.tune.terrain_seed ? "the training" : "the held-out") +
                     " terrains: the tie-break must choose on terrains of its own");
  for (const std::string& foot : cfg.tune.feet) {
    const std::vector<TuneParameter> params = tune_parameters_for(cfg, foot);
    if (params.empty())
      throw UsageError("tune: key 'tune.parameters': nothing to tune for foot " + foot + " (only other feet's keys)");
    const std::vector<double> x = start_values(cfg, params);
    make_plan(candidate_config(cfg, foot, params, x));
    make_plan(validation_config(cfg, foot, params, x));
    if (cfg.tune.tiebreak_terrains > 0) make_plan(tiebreak_config(cfg, foot, params, x));
  }
}

FootTune tune_foot(const Config& cfg, const std::string& foot, const RoundEvaluator& evaluate,
                   const TiebreakEvaluator& tiebreak) {
  FootTune t;
  t.foot = foot;
  t.params = tune_parameters_for(cfg, foot);
  const OptimizerSettings settings{cfg.tune.optimizer, cfg.tune.optimizer_seed, cfg.tune.budget, cfg.tune.population};
  int round = 0;
  const RoundObjective f = [&](const std::vector<std::vector<double>>& xs) {
    const std::vector<Score> scores = evaluate(xs, static_cast<int>(t.rows.size()) + 1);
    ++round;
    std::vector<double> y;
    for (std::size_t j = 0; j < xs.size(); ++j) {
      t.rows.push_back({foot, round, static_cast<int>(j), xs[j], scores.at(j)});
      y.push_back(scores[j].objective);
    }
    return y;
  };
  const Minimum m = minimize_rounds(bounds_of(t.params), start_values(cfg, t.params), settings, f);
  t.stop = m.stop;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.rows[i].score.objective < t.rows[t.best].score.objective) t.best = i;
  const std::vector<std::size_t> tied = tied_evaluations(t.rows, t.best);
  std::string tie = tie_warning(foot, t.rows, t.best);
  if (tiebreak && tied.size() > 1) {
    std::vector<std::vector<double>> xs;
    std::vector<int> numbers;
    for (std::size_t i : tied)  // each candidate once: the search may ask a point again (at a bound)
      if (std::find(xs.begin(), xs.end(), t.rows[i].values) == xs.end())
        xs.push_back(t.rows[i].values), numbers.push_back(static_cast<int>(i) + 1);
    const std::vector<Score> scores = tiebreak(xs, numbers);
    for (std::size_t j = 0; j < xs.size(); ++j)
      t.tiebreak.push_back({static_cast<std::size_t>(numbers[j] - 1), scores.at(j)});
    t.best = tiebreak_pick(t.tiebreak);
    tie = tiebreak_warning(t, tied.size(), cfg.tune.tiebreak_terrains, cfg.tune.tiebreak_seed);
  }
  t.warnings = bound_warnings(foot, t.params, t.rows[t.best].values);
  if (!tie.empty()) t.warnings.push_back(tie);
  return t;
}

namespace {

// the held-out batch of a foot's best, its paired comparison and report; best.toml
void validate_foot(const Config& cfg, FootTune& t, const std::string& dir, int threads) {
  const std::vector<double>& best = t.rows[t.best].values;
  write_file_atomic(dir + "/" + t.foot + "/best.toml",
                    "# hopbench tune: foot " + t.foot + " at its best of " + std::to_string(t.rows.size()) +
                        " evaluations (objective " + g9(t.rows[t.best].score.objective) +
                        (t.tiebreak.empty() ? std::string()
                                            : ", evaluation " + std::to_string(t.best + 1) +
                                                  ", the tie-break's pick of " + std::to_string(t.tiebreak.size())) +
                        "); 'hopbench run' takes it as it is\n" +
                        to_toml(tuned_config(cfg, t.foot, t.params, best), true));
  const Config v = validation_config(cfg, t.foot, t.params, best);
  const std::vector<RunRow> rows = run_part(v, dir + "/" + t.foot + "/validation", threads, true);
  std::vector<RunRow> plain, tuned;
  for (const RunRow& r : rows) (r.variant == "default" ? plain : tuned).push_back(r);
  t.held_out_default = score_runs(plain, v);
  t.held_out_tuned = score_runs(tuned, v);
  for (const ComparisonRow& c : compare_pairs(rows, cfg.eval.alpha))
    if (c.terrain_class == "all") t.held_out = c;
}

void print_foot(const FootTune& t) {
  const ComparisonRow& c = t.held_out;
  std::fprintf(stderr,
               "hopbench tune: foot %s: best objective %.4f at evaluation %d of %zu (%s); held out: falls default "
               "%d/%d, tuned %d/%d (McNemar p %.3g, %s)\n",
               t.foot.c_str(), t.rows[t.best].score.objective, static_cast<int>(t.best) + 1, t.rows.size(), t.stop.c_str(),
               t.held_out_default.falls + t.held_out_default.sim_errors, t.held_out_default.runs,
               t.held_out_tuned.falls + t.held_out_tuned.sim_errors, t.held_out_tuned.runs, c.p_exact,
               c.verdict == "b_better" ? "tuned better" : c.verdict == "a_better" ? "default better" : "no difference");
  for (const std::string& w : t.warnings) std::fprintf(stderr, "hopbench tune: warning: %s\n", w.c_str());
}

TuneReportFoot report_foot(const FootTune& t) {
  TuneReportFoot r;
  r.foot = t.foot;
  for (const TuneParameter& p : t.params) r.keys.push_back(p.key);
  for (const TuneRow& row : t.rows) {
    r.objective.push_back(row.score.objective);
    std::vector<double> u;
    for (std::size_t i = 0; i < t.params.size(); ++i)
      u.push_back(unit_of({t.params[i].lo, t.params[i].hi, t.params[i].log}, row.values[i]));
    r.units.push_back(u);
  }
  r.best = t.best;
  r.best_values = t.rows[t.best].values;
  r.held_out = t.held_out;
  r.default_failures = t.held_out_default.falls + t.held_out_default.sim_errors;
  r.tuned_failures = t.held_out_tuned.falls + t.held_out_tuned.sim_errors;
  r.held_out_runs = t.held_out_tuned.runs;
  r.warnings = t.warnings;
  return r;
}

bool complete_batch(const std::string& d) {
  return path_kind(d + "/manifest.json") == PathKind::regular && path_kind(d + "/journal.log") == PathKind::missing;
}

// the batch of a candidate: candidate_config (training) or tiebreak_config
using CandidateBatch = Config (*)(const Config&, const std::string&, const std::vector<TuneParameter>&,
                                  const std::vector<double>&);

// candidates, each an ordinary batch (`make`) in its own folder (`dirs`), run together: OpenMP over
// the candidates, and each batch's own loop over its terrains in the threads left to it (nested);
// every batch is deterministic at any thread count, so the scores are too
std::vector<Score> run_candidates(const Config& cfg, const std::string& foot,
                                  const std::vector<std::vector<double>>& xs, const std::vector<std::string>& dirs,
                                  CandidateBatch make, int threads, std::vector<char>& before,
                                  const std::function<void(int, const Score&, bool)>& each_done = nullptr) {
  const int n = static_cast<int>(xs.size());
  const std::vector<TuneParameter> params = tune_parameters_for(cfg, foot);
  std::vector<Score> scores(xs.size());
  std::vector<std::exception_ptr> errors(xs.size());
  before.assign(xs.size(), 0);
  auto one = [&](int j, int inner) {
    try {
      const std::string& d = dirs.at(j);
      before[j] = complete_batch(d);
      const Config c = make(cfg, foot, params, xs[j]);
      scores[j] = score_runs(run_part(c, d, inner), c);
      if (each_done) {
#pragma omp critical(hopbench_tune_progress)
        each_done(j, scores[j], before[j]);
      }
    } catch (...) {
      errors[j] = std::current_exception();
    }
  };
  if (n == 1) {
    one(0, threads);
  } else {
    ode_init_process();  // once, before the batches start together
    omp_set_max_active_levels(2);
#pragma omp parallel for num_threads(std::min(n, threads)) schedule(static, 1)
    for (int j = 0; j < n; ++j) one(j, n >= threads ? 1 : threads / n + (j < threads % n ? 1 : 0));
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return scores;
}

// the tie-break's evaluator: every tied candidate's batch on the tie-break terrains, run together
TiebreakEvaluator tiebreak_round(const Config& cfg, const std::string& foot, const std::string& dir, int threads) {
  return [&cfg, foot, dir, threads](const std::vector<std::vector<double>>& xs, const std::vector<int>& evaluations) {
    std::fprintf(stderr,
                 "hopbench tune: foot %s: %zu distinct candidates share the best objective; each runs on %d tie-break "
                 "terrains\n",
                 foot.c_str(), xs.size(), cfg.tune.tiebreak_terrains);
    std::vector<std::string> dirs;
    for (int e : evaluations) dirs.push_back(eval_dir(dir, foot, e, "tiebreak"));
    std::vector<char> before;
    int done = 0;
    const auto line = [&](int j, const Score& s, bool was_done) {
      std::fprintf(stderr, "hopbench tune: foot %s tie-break %d/%zu: evaluation %d: objective %.4f (falls %d/%d)%s\n",
                   foot.c_str(), ++done, xs.size(), evaluations[j], s.objective, s.falls + s.sim_errors, s.runs,
                   was_done ? " (done before)" : "");
    };
    return run_candidates(cfg, foot, xs, dirs, tiebreak_config, threads, before, line);
  };
}

}  // namespace

int run_tune(const Config& cfg, const TuneOptions& opt) {
  check_tune_config(cfg);
  const std::unique_ptr<DirLock> lock = prepare_out_dir(cfg, opt);
  const std::string& dir = opt.out_dir;
  const int threads = opt.threads > 0 ? opt.threads : cfg.batch.threads > 0 ? cfg.batch.threads : omp_get_num_procs();
  TuneProgress progress(cfg.tune.budget * static_cast<int>(cfg.tune.feet.size()));
  std::vector<FootTune> feet;
  try {
    for (const std::string& foot : cfg.tune.feet) {
      double best = 0;
      const RoundEvaluator round = [&](const std::vector<std::vector<double>>& xs, int first) {
        std::vector<char> before;
        std::vector<std::string> dirs;
        for (std::size_t j = 0; j < xs.size(); ++j) dirs.push_back(eval_dir(dir, foot, first + static_cast<int>(j)));
        progress.restart_clock();
        const std::vector<Score> scores = run_candidates(cfg, foot, xs, dirs, candidate_config, threads, before);
        for (std::size_t j = 0; j < scores.size(); ++j) {
          const int e = first + static_cast<int>(j);
          best = e == 1 ? scores[j].objective : std::min(best, scores[j].objective);
          progress.done(foot, e, cfg.tune.budget, scores[j], best, !before[j]);
        }
        return scores;
      };
      FootTune t =
          tune_foot(cfg, foot, round,
                    cfg.tune.tiebreak_terrains > 0 ? tiebreak_round(cfg, foot, dir, threads) : TiebreakEvaluator());
      feet.push_back(t);
      write_file_atomic(dir + "/tune.csv", tune_csv(cfg, feet));
      if (!feet.back().tiebreak.empty()) write_file_atomic(dir + "/tiebreak.csv", tiebreak_csv(feet));
      validate_foot(cfg, feet.back(), dir, threads);
      print_foot(feet.back());
    }
  } catch (const StopRequested& s) {
    if (!feet.empty()) write_file_atomic(dir + "/tune.csv", tune_csv(cfg, feet));
    std::fprintf(stderr, "hopbench tune: stopped; finished evaluations are kept. Resume with:\n"
                 "  hopbench tune %s/%s --out %s --resume\n", dir.c_str(), kMarker, dir.c_str());
    return s.status;
  }
  std::vector<TuneReportFoot> report;
  for (const FootTune& t : feet) report.push_back(report_foot(t));
  write_file_atomic(dir + "/report.html", tune_report_html(report, cfg.tune.optimizer, cfg.tune.budget));
  std::fprintf(stderr, "hopbench tune: done -> %s (tune.csv, FOOT/best.toml, FOOT/validation, report.html)\n",
               dir.c_str());
  return 0;
}

}  // namespace hop
