// replay.cpp: `hopbench replay` — one run exactly as a batch ran it (or a new run: on a user's
// profile, with another foot, or with --set), with a trace and a strobe picture.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

#include "batch/adaptive.h"
#include "batch/batch.h"
#include "batch/batch_files.h"
#include "batch/verify.h"
#include "batch/output.h"
#include "eval/csv.h"
#include "eval/evaluate.h"
#include "report/strobe_svg.h"
#include "terrain/terrain_io.h"
#include "util/files.h"

namespace hop {

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// The config of the replay without --set: the batch's, or a file's (or the defaults).
Config replay_base_config(const ReplayOptions& opt) {
  try {
    return !opt.dir.empty()              ? load_dir_config(opt.dir)
           : opt.config_file.empty() ? default_config()
                                     : load_config(opt.config_file);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
}

/// The base config with every --set applied (all bad ones named).
Config with_settings(Config cfg, const ReplayOptions& opt) {
  ConfigErrors errors;
  for (const std::string& s : opt.settings) errors.attempt([&] { apply_setting(cfg, s, "--set " + s); });
  try {
    errors.throw_if_any();
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  return cfg;
}

int replay_variant(const Config& cfg, const std::string& name, const std::string& whose) {
  if (name.empty()) return 0;
  for (std::size_t i = 0; i < cfg.variants.size(); ++i)
    if (cfg.variants[i].name == name) return static_cast<int>(i);
  std::vector<std::string> names;
  for (const Variant& v : cfg.variants) names.push_back(v.name);
  throw UsageError("--variant '" + name + "': no such variant in " + whose + " (it has " + joined(names) + ")");
}

Terrain replay_terrain(const BatchPlan* plan, const ReplayOptions& opt) {
  if (plan) {
    if (opt.terrain_index < 0 || opt.terrain_index >= plan->terrain_count)
      throw UsageError("--terrain " + std::to_string(opt.terrain_index) + ": the batch has terrains 0.." +
                       std::to_string(plan->terrain_count - 1));
    return plan->terrain(opt.terrain_index);
  }
  try {
    return read_terrain_file(opt.terrain_file, 0);
  } catch (const TerrainFileError& e) {
    throw UsageError(e.what());
  }
}

// the shard DIR holds ("1/1" for a whole batch): from its manifest, else from its journal
Shard dir_shard(const std::string& dir) {
  try {
    if (path_kind(dir + "/manifest.json") == PathKind::regular) {
      nlohmann::json m = nlohmann::json::parse(read_file(dir + "/manifest.json"), nullptr, false);
      if (m.is_object() && m.contains("shard") && m["shard"].is_string()) return parse_shard(m["shard"]);
    }
    JournalHead h = read_journal_head(dir + "/journal.log");
    if (h.version == kJournalVersion) return parse_shard(h.shard);
  } catch (const std::exception&) {
  }
  return Shard{};
}

// what stderr says about the run: the batch's (checked against DIR/runs.csv), or a new one; true
// when it is the batch's run and differs from its row
bool say_what_run(const ReplayOptions& opt, const BatchPlan* plan, const std::string& new_because,
                  const RunRow& replayed, const std::string& label) {
  if (!new_because.empty()) {
    std::fprintf(stderr, "hopbench: %s: a new run (%s), not a row of any batch's runs.csv\n", label.c_str(),
                 new_because.c_str());
    return false;
  }
  const std::string runs_csv = opt.dir + "/runs.csv";
  const Shard shard = dir_shard(opt.dir);
  // run index = (terrain · feet + foot) · variants + variant (batch/batch.h, BatchPlan)
  const std::int64_t feet = static_cast<std::int64_t>(plan->feet.size());
  const std::int64_t variants = static_cast<std::int64_t>(plan->variant_configs.size());
  const std::int64_t foot = std::find(plan->feet.begin(), plan->feet.end(), replayed.foot) - plan->feet.begin();
  const std::int64_t run = (static_cast<std::int64_t>(opt.terrain_index) * feet + foot) * variants +
                           replay_variant(plan->config, replayed.variant, "the batch");
  if (!plan->in_shard(run, shard)) {
    std::fprintf(stderr, "hopbench: %s: the batch's run, but not one of shard %s that %s holds (its row is in "
                         "shard %d/%d's runs.csv)\n",
                 label.c_str(), shard.str().c_str(), opt.dir.c_str(),
                 plan->shard_of(run, shard.count) + 1, shard.count);
    return false;
  }
  if (path_kind(runs_csv) != PathKind::regular) {
    std::fprintf(stderr, "hopbench: %s: the batch's run; %s is not written yet (an unfinished batch)\n",
                 label.c_str(), runs_csv.c_str());
    return false;
  }
  try {
    for (const RunRow& r : read_runs_csv(runs_csv))
      if (r.terrain == replayed.terrain && r.foot == replayed.foot && r.variant == replayed.variant) {
        // a row of the previous runs.csv version does not know its backward hops
        RunRow same = replayed;
        if (r.backward_hops < 0) same.backward_hops = -1;
        if (format_csv(r) == format_csv(same)) {
          std::fprintf(stderr, "hopbench: %s: the batch's run, the same as its row of %s\n", label.c_str(),
                       runs_csv.c_str());
          return false;
        }
        std::fprintf(stderr,
                     "hopbench: %s: the replay differs from its row of %s (was %s/config.toml edited after the "
                     "batch ran? 'hopbench verify %s' checks it); exit 1\n",
                     label.c_str(), runs_csv.c_str(), opt.dir.c_str(), opt.dir.c_str());
        return true;
      }
    std::fprintf(stderr, "hopbench: warning: %s: the batch's run, but %s has no row of it\n", label.c_str(),
                 runs_csv.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hopbench: warning: %s: cannot compare with %s: %s\n", label.c_str(), runs_csv.c_str(),
                 e.what());
  }
  return false;
}

// a period in seconds as milliseconds, "%g"
std::string ms_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s * 1000.0);
  return buf;
}

// the samples of `trace` at `period_s`: the first at or after each multiple of the period, the
// rule the simulator traces by (a trace recorded at a divisor of the period gives the same rows)
std::vector<TraceSample> every(const std::vector<TraceSample>& trace, double period_s) {
  std::vector<TraceSample> out;
  double next = trace.empty() ? 0 : trace.front().t;
  for (const TraceSample& s : trace) {
    if (s.t + 1e-9 < next) continue;
    out.push_back(s);
    next += period_s;
    while (s.t + 1e-9 >= next) next += period_s;  // a coarser trace: no row twice
  }
  return out;
}

}  // namespace

int replay_run(const ReplayOptions& opt) {
  // the output files first: a directory, device, fifo or socket there is refused before the run
  const std::string trace_target = opt.trace_file.empty() ? "" : output_file_beside_batches("--trace", opt.trace_file);
  const std::string svg_target = opt.svg_file.empty() ? "" : output_file_beside_batches("--svg", opt.svg_file);
  if (!(opt.strobe_ms > 0)) throw UsageError("--strobe-ms must be positive");
  if (!(opt.trace_ms >= 0)) throw UsageError("--trace-ms must be positive");
  const double strobe_s = opt.strobe_ms / 1000.0, trace_s = (opt.trace_ms > 0 ? opt.trace_ms : opt.strobe_ms) / 1000.0;
  Foot replayed_foot = Foot::A;
  if (!parse_foot(opt.foot, &replayed_foot))
    throw UsageError("--foot '" + opt.foot + "': must be one of " + joined(foot_names()));
  const std::string foot = foot_name(replayed_foot);

  const Config base = replay_base_config(opt);
  const bool from_dir = !opt.dir.empty();
  // a run the batch did not make is refused unless --new-run says that is meant
  std::string new_because;
  if (!from_dir) {
    new_because = "on --terrain-file " + opt.terrain_file;
  } else {
    if (std::find(base.batch.feet.begin(), base.batch.feet.end(), foot) == base.batch.feet.end())
      new_because = "foot " + foot + ": the batch ran feet " + joined(base.batch.feet) + " (batch.feet)";
    else if (!opt.settings.empty())
      new_because = "--set changes the batch's run";
    if (!new_because.empty() && !opt.new_run)
      throw UsageError("replay: " + new_because + ", so " + opt.dir +
                       "/runs.csv has no such run; add --new-run to simulate it as a new run");
  }
  Config cfg = with_settings(base, opt);
  const int var = replay_variant(cfg, opt.variant, from_dir ? "the batch" : "the config");
  std::unique_ptr<BatchPlan> plan;
  // the batch's terrains from its own copies (the files it was run on may have moved or changed)
  if (from_dir) {
    plan = std::make_unique<BatchPlan>(
        make_plan(cfg.batch.terrain_files == base.batch.terrain_files ? with_terrain_copies(cfg, opt.dir) : cfg));
    load_chosen_difficulties(*plan, opt.dir);
  }
  Terrain terrain = replay_terrain(plan.get(), opt);
  Config vc = resolve_variant(cfg, cfg.variants[static_cast<std::size_t>(var)]);
  if (!from_dir) check_terrain_room(terrain, vc.sim, opt.terrain_file);
  // a period below the physics step has no samples to draw from
  for (const auto& [option, period_s] : {std::pair<const char*, double>{"--strobe-ms", strobe_s}, {"--trace-ms", trace_s}})
    if (period_s < vc.sim.dt)
      throw UsageError(std::string(option) + " " + ms_text(period_s) +
                       ": below the physics step sim.dt = " + ms_text(vc.sim.dt) + " ms");

  ode_init_process();
  ode_init_thread();
  RunOptions ro;
  ro.trace_period_s = std::min(strobe_s, trace_s);  // the finer one; the other is taken from it
  SimSetup su = sim_setup(vc, replayed_foot);
  su.jitter = start_jitter(vc, terrain.index, su.foot, su.variant);  // the batch's run, as it ran
  RunResult rr = simulate_run(terrain, su, ro);
  RunEvaluation ev = evaluate_run(rr.record, terrain, vc.eval);
  if (!opt.trace_file.empty()) {
    std::ostringstream t;
    write_trace_csv(t, trace_s > strobe_s ? every(rr.trace, trace_s) : rr.trace);
    write_output_file(trace_target, t.str());
  }
  const std::string& vname = cfg.variants[static_cast<std::size_t>(var)].name;
  if (!opt.svg_file.empty()) {
    std::string title = "terrain " + std::to_string(terrain.index) + " (" + terrain.terrain_class + "), foot " +
                        foot + ", variant " + vname + ": " + to_string(ev.run.outcome) +
                        (new_because.empty() ? "" : " (new run)");
    // the strobe rows only: a finer --trace-ms changes neither the outlines nor the picture's extent
    write_output_file(svg_target, strobe_svg(terrain, every(rr.trace, strobe_s), strobe_s, title,
                                             strobe_end_of(ev.run)));  // the fall marked
  }
  std::fputs(runs_csv_header().c_str(), stdout);
  std::fputs(format_csv(ev.run).c_str(), stdout);
  std::fflush(stdout);
  // a replay that does not reproduce the batch's row is not a success
  return say_what_run(opt, plan.get(), new_because, ev.run,
                      "terrain " + std::to_string(terrain.index) + ", foot " + foot + ", variant " + vname)
             ? 1
             : 0;
}

}  // namespace hop
