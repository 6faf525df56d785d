// adaptive.cpp: an adaptive batch in rounds — the Psi choice of each round's difficulties per class
// from the journal's results of the earlier rounds.
#include "batch/adaptive.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <sstream>
#include <string>

#include "eval/csv.h"
#include "eval/psi.h"
#include "eval/summary.h"
#include "terrain/generator.h"
#include "util/files.h"

namespace hop {

namespace {

// the runs of terrains [first, last), in run index order
std::vector<std::int64_t> runs_of_terrains(const BatchPlan& plan, int first, int last) {
  const std::int64_t per = static_cast<std::int64_t>(plan.feet.size() * plan.variant_configs.size());
  std::vector<std::int64_t> r;
  for (std::int64_t i = first * per; i < last * per; ++i) r.push_back(i);
  return r;
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string design_label(const BatchPlan& plan, std::size_t foot, std::size_t variant) {
  return run_label(plan.feet[foot], plan.variant_configs[variant].variants.front().name);
}

}  // namespace

void check_adaptive(const BatchPlan& plan) {
  if (!is_adaptive(plan)) return;
  if (plan.from_files)
    throw UsageError("batch.sampler = \"adaptive\" chooses the difficulty of generated terrains; it cannot run on "
                     "--terrain-file / batch.terrain_files (use batch.sampler = \"grid\")");
  if (plan.config.batch.levels == 0)
    throw UsageError("batch.sampler = \"adaptive\" needs terrains with a difficulty: batch.levels = 0 turns them off");
}

std::vector<double> choose_round(const BatchPlan& plan, const std::vector<RunRow>& earlier, int first, int last) {
  static const PsiGrid grid;  // the default grid: immutable, built once
  const Config& cfg = plan.config;
  // the trials of each (class, design) so far
  std::map<std::pair<std::string, std::string>, std::vector<Trial>> trials;
  for (const RunRow& r : earlier)
    if (!is_sim_error(r) && std::isfinite(r.difficulty))
      trials[{r.terrain_class, run_label(r.foot, r.variant)}].push_back({r.difficulty, is_fall(r)});
  // the round's terrains of each class, in index order
  std::map<std::string, std::vector<int>> by_class;
  std::vector<double> out(static_cast<std::size_t>(last - first), 0.0);
  for (int i = first; i < last; ++i) {
    const std::string cls = terrain_class_of(cfg.terrain, cfg.batch.seed, i);
    if (cls != "flat") by_class[cls].push_back(i);  // flat ground has no difficulty knob: d = 0
  }
  for (const auto& [cls, terrains] : by_class) {
    std::vector<std::vector<double>> posteriors;
    for (std::size_t f = 0; f < plan.feet.size(); ++f)
      for (std::size_t v = 0; v < plan.variant_configs.size(); ++v) {
        auto it = trials.find({cls, design_label(plan, f, v)});
        const std::vector<Trial> none;
        posteriors.push_back(psi_posterior(grid, aggregate_levels(it == trials.end() ? none : it->second)));
      }
    const std::vector<double> d = psi_choose(grid, posteriors, static_cast<int>(terrains.size()));
    for (std::size_t k = 0; k < terrains.size(); ++k) out[static_cast<std::size_t>(terrains[k] - first)] = d[k];
  }
  return out;
}

namespace {

// the difficulty (and class) of every terrain of `plan` in the batch folder `dir`'s terrains.csv;
// `missing` says why the file may be absent
void read_terrain_difficulties(BatchPlan& plan, const std::string& dir, const std::string& missing,
                               bool check_class) {
  const std::string path = dir + "/terrains.csv";
  const PathKind kind = path_kind(path);
  if (kind == PathKind::missing) throw UsageError(path + ": missing; " + missing);
  if (kind != PathKind::regular) throw UsageError(path + ": " + path_kind_name(kind) + ", not a file");
  std::istringstream in(read_file_nofollow(path));
  std::string line;
  auto fields = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    return f;
  };
  std::getline(in, line);
  const std::vector<std::string> head = fields(line);
  auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const std::size_t col = column("difficulty"), cls_col = column("terrain_class");
  const Config& cfg = plan.config;
  std::vector<bool> seen(plan.difficulties.size(), false);
  for (int n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> f = fields(line);
    char* end = nullptr;
    const long i = f.empty() ? -1 : std::strtol(f[0].c_str(), &end, 10);
    const double d = col < f.size() ? std::strtod(f[col].c_str(), nullptr) : NAN;
    if (check_class && i >= plan.terrain_count && !*end)  // (an empty line: i = -1, `end` unset)
      throw UsageError(path + ": line " + std::to_string(n) + ": terrain " + std::to_string(i) + ", but this batch has " +
                       std::to_string(plan.terrain_count) + " (batch.difficulties_from needs the same batch.terrains)");
    if (i < 0 || i >= plan.terrain_count || *end || !(d >= 0 && d <= 1))
      throw UsageError(path + ": line " + std::to_string(n) + ": not a terrain of this batch with a difficulty");
    if (check_class) {
      const std::string want = terrain_class_of(cfg.terrain, cfg.batch.seed, static_cast<int>(i));
      const std::string got = cls_col < f.size() ? f[cls_col] : "";
      if (got != want)
        throw UsageError(path + ": line " + std::to_string(n) + ": terrain " + std::to_string(i) + " is " + got +
                         " there but " + want + " in this batch: batch.difficulties_from needs the same terrains "
                         "(batch.seed, batch.terrains and the [terrain] classes of that batch)");
    }
    plan.difficulties[static_cast<std::size_t>(i)] = d;
    seen[static_cast<std::size_t>(i)] = true;
  }
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) throw UsageError(path + ": terrain " + std::to_string(i) + " missing");
}

}  // namespace

void load_chosen_difficulties(BatchPlan& plan, const std::string& dir) {
  if (!has_chosen_difficulties(plan)) return;
  read_terrain_difficulties(plan, dir,
                            is_adaptive(plan) ? "an adaptive batch's terrains are written when its last round is done"
                                              : "a batch's terrains.csv is written before its first run",
                            false);
}

void load_design_difficulties(BatchPlan& plan) {
  const std::string& dir = plan.config.batch.difficulties_from;
  if (dir.empty()) return;
  if (path_kind(dir) != PathKind::directory)
    throw UsageError("batch.difficulties_from: " + dir + ": not a batch folder");
  read_terrain_difficulties(plan, dir, "batch.difficulties_from needs a finished batch", true);
}

bool run_rounds(BatchPlan& plan, const Journal& journal, const Shard& shard, const OtherShardRows& other_rows,
                const std::function<void(const BatchPlan&, const std::vector<std::int64_t>&)>& run,
                double& choice_cpu_s) {
  const int size = plan.config.batch.round_size;
  std::vector<RunRow> earlier;
  choice_cpu_s = 0;
  for (int first = 0, round = 1; first < plan.terrain_count; first += size, ++round) {
    const int last = std::min(plan.terrain_count, first + size);
    const double t0 = thread_cpu_seconds();
    const std::vector<double> d = choose_round(plan, earlier, first, last);
    choice_cpu_s += thread_cpu_seconds() - t0;
    std::copy(d.begin(), d.end(), plan.difficulties.begin() + first);
    const std::vector<std::int64_t> runs = runs_of_terrains(plan, first, last);
    std::vector<std::int64_t> todo, others;
    for (std::int64_t r : runs)
      if (!plan.in_shard(r, shard)) others.push_back(r);
      else if (!journal.has(r)) todo.push_back(r);
    if (!todo.empty()) run(plan, todo);
    const double t1 = thread_cpu_seconds();
    std::map<std::int64_t, RunRow> rows;
    for (std::int64_t r : runs) {
      if (!plan.in_shard(r, shard)) continue;
      if (!journal.has(r)) return false;
      rows[r] = parse_run_row(journal.read(r).runs_line, journal.path() + ": run " + std::to_string(r));
    }
    // the other shards' runs are needed for the next round's choice (none after the last round)
    if (last < plan.terrain_count && !others.empty() && !other_rows(others, round, rows)) return false;
    for (auto& [r, row] : rows) {
      const double want = plan.difficulties[static_cast<std::size_t>(row.terrain)];
      if (!(std::abs(row.difficulty - want) < 5e-5))  // runs.csv writes the difficulty to 4 decimals
        throw RuntimeFailure(journal.path() + ": run " + std::to_string(r) + " ran terrain " +
                             std::to_string(row.terrain) + " at difficulty " + std::to_string(row.difficulty) +
                             ", but the adaptive sequence chooses " + std::to_string(want) +
                             "; start the batch over with --force");
      earlier.push_back(std::move(row));
    }
    choice_cpu_s += thread_cpu_seconds() - t1;
  }
  return true;
}

double run_plan(BatchPlan& plan, const std::vector<std::int64_t>& todo, const Journal& journal, const Shard& shard,
                const OtherShardRows& other_rows,
                const std::function<void(const BatchPlan&, const std::vector<std::int64_t>&)>& run) {
  double choice_cpu_s = 0;
  if (is_adaptive(plan))
    run_rounds(plan, journal, shard, other_rows, run, choice_cpu_s);
  else
    run(plan, todo);
  return choice_cpu_s;
}

}  // namespace hop
