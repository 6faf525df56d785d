// evaluation.cpp: a tune's candidates as ordinary batches (plan, runner and journal of the batch
// layer), and their score.
#include "tune/evaluation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "batch/batch_files.h"
#include "eval/csv.h"
#include "eval/record.h"
#include "util/errors.h"
#include "util/files.h"

namespace hop {

Score score_runs(const std::vector<RunRow>& rows, const Config& cfg) {
  Score s;
  const double full = std::fabs(cfg.controller.desired_speed) * cfg.batch.duration_s;
  double share = 0, distance = 0;
  for (const RunRow& r : rows) {
    ++s.runs;
    s.falls += is_fall(r.outcome) ? 1 : 0;
    s.sim_errors += r.outcome == Outcome::sim_error ? 1 : 0;
    const double d = std::isfinite(r.distance_m) ? r.distance_m : 0.0;
    distance += d;
    share += full > 0 ? std::clamp(d / full, 0.0, 1.0) : 1.0;
  }
  if (s.runs == 0) return s;
  s.distance_m = distance / s.runs;
  s.distance_share = share / s.runs;
  s.objective = static_cast<double>(s.falls + s.sim_errors) / s.runs +
                cfg.tune.distance_weight * (1.0 - s.distance_share);
  return s;
}

namespace {

// the dotted key's parts: the order in which the TOML reader walks a variant's nested tables
std::vector<std::string> key_parts(const std::string& key) {
  std::vector<std::string> parts;
  for (std::size_t b = 0, e; b <= key.size(); b = e + 1) {
    e = std::min(key.find('.', b), key.size());
    parts.push_back(key.substr(b, e - b));
  }
  return parts;
}

// the overrides in the order config.toml reads them back, so that the batch's config.toml is its
// config (verify, --resume)
Variant overrides(const std::string& name, const std::vector<TuneParameter>& params, const std::vector<double>& values) {
  Variant v;
  v.name = name;
  for (std::size_t i = 0; i < params.size(); ++i) v.overrides.emplace_back(params[i].key, Value(values[i]));
  std::sort(v.overrides.begin(), v.overrides.end(),
            [](const auto& a, const auto& b) { return key_parts(a.first) < key_parts(b.first); });
  return v;
}

// the base config on other terrains (tune.terrain_class as in training), for one foot
Config on_terrains(const Config& base, const std::string& foot, int terrains, std::uint64_t seed) {
  Config c = training_terrain_config(base);
  c.batch.terrains = terrains;
  c.batch.seed = seed;
  c.batch.feet = {foot};
  return c;
}

}  // namespace

Config tuned_config(const Config& base, const std::string& foot, const std::vector<TuneParameter>& params,
                    const std::vector<double>& values) {
  Config c = base;
  c.batch.feet = {foot};
  for (std::size_t i = 0; i < params.size(); ++i) set_key(c, params[i].key, Value(values[i]), "tuned config");
  return c;
}

Config candidate_config(const Config& base, const std::string& foot, const std::vector<TuneParameter>& params,
                        const std::vector<double>& values) {
  Config c = on_terrains(base, foot, base.tune.terrains, base.tune.terrain_seed);
  c.variants = {overrides("candidate", params, values)};
  return c;
}

Config tiebreak_config(const Config& base, const std::string& foot, const std::vector<TuneParameter>& params,
                       const std::vector<double>& values) {
  Config c = on_terrains(base, foot, base.tune.tiebreak_terrains, base.tune.tiebreak_seed);
  c.variants = {overrides("candidate", params, values)};
  return c;
}

Config validation_config(const Config& base, const std::string& foot, const std::vector<TuneParameter>& params,
                         const std::vector<double>& values) {
  Config c = on_terrains(base, foot, base.tune.validation_terrains, base.tune.validation_seed);
  Variant plain;
  plain.name = "default";
  c.variants = {plain, overrides("tuned", params, values)};
  return c;
}

std::vector<RunRow> run_part(const Config& cfg, const std::string& dir, int threads, bool write_report) {
  namespace fs = std::filesystem;
  const bool manifest = path_kind(dir + "/manifest.json") == PathKind::regular;
  const bool journal = path_kind(dir + "/journal.log") == PathKind::regular;
  if (manifest && !journal) {
    const nlohmann::json m = read_manifest(dir);
    if (m.value("complete", false)) {
      if (m["config_hash"] != config_hash(make_plan(cfg).config))
        throw UsageError(dir + ": holds a batch of another config than this tune's (the tune's config changed?); "
                         "start the tune over with --force");
      return read_runs_csv(dir + "/runs.csv");
    }
  }
  // a folder the tune made but killed before its batch's journal: nothing of a batch in it yet
  if (!manifest && !journal && path_kind(dir) == PathKind::directory) fs::remove_all(dir);
  BatchOptions o;
  o.out_dir = dir;
  o.threads = threads;
  o.resume = manifest || journal;
  o.progress = ProgressMode::never;
  o.write_report = write_report;
  o.print_summary = false;
  o.command_line = "hopbench tune (a part)";
  const int status = run_batch(cfg, o);
  // exit 3 of a complete batch says that every run was a sim_error: a result, scored as such
  const bool complete = path_kind(dir + "/manifest.json") == PathKind::regular &&
                        path_kind(dir + "/journal.log") == PathKind::missing &&
                        read_manifest(dir).value("complete", false);
  if (!complete) throw StopRequested{status == 0 ? 3 : status};
  return read_runs_csv(dir + "/runs.csv");
}

}  // namespace hop
