// replay.cpp: `hopbench replay` — one run exactly as a batch ran it (or on a user's profile), with a
// trace and a strobe picture.
#include <cstdio>
#include <sstream>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "eval/csv.h"
#include "eval/evaluate.h"
#include "report/strobe_svg.h"
#include "terrain/terrain_io.h"
#include "util/files.h"

namespace hop {

namespace {

/// The config of the replay: the batch's, or a file's (or the defaults), with --set applied.
Config replay_config(const ReplayOptions& opt) {
  try {
    Config cfg = !opt.dir.empty()              ? load_dir_config(opt.dir)
                 : opt.config_file.empty() ? default_config()
                                           : load_config(opt.config_file);
    for (const std::string& s : opt.settings) apply_setting(cfg, s, "--set " + s);
    return cfg;
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
}

const Variant& replay_variant(const Config& cfg, const std::string& name) {
  if (name.empty()) return cfg.variants.front();
  for (const Variant& v : cfg.variants)
    if (v.name == name) return v;
  throw UsageError("--variant '" + name + "': no such variant in the config");
}

Terrain replay_terrain(const Config& cfg, const ReplayOptions& opt) {
  if (!opt.dir.empty()) {
    BatchPlan plan = make_plan(cfg);
    if (opt.terrain_index < 0 || opt.terrain_index >= plan.terrain_count)
      throw UsageError("--terrain " + std::to_string(opt.terrain_index) + ": the batch has terrains 0.." +
                       std::to_string(plan.terrain_count - 1));
    return plan.terrain(opt.terrain_index);
  }
  try {
    return read_terrain_file(opt.terrain_file, 0);
  } catch (const TerrainFileError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

int replay_run(const ReplayOptions& opt) {
  // the output files first: a directory, device, fifo or socket there is refused before the run
  const std::string trace_target = opt.trace_file.empty() ? "" : output_file_target("--trace", opt.trace_file);
  const std::string svg_target = opt.svg_file.empty() ? "" : output_file_target("--svg", opt.svg_file);
  Config cfg = replay_config(opt);
  if (opt.foot != "A" && opt.foot != "B" && opt.foot != "C")
    throw UsageError("--foot '" + opt.foot + "': must be A, B or C");
  const Variant& var = replay_variant(cfg, opt.variant);
  Terrain terrain = replay_terrain(cfg, opt);
  if (!(opt.strobe_ms > 0)) throw UsageError("--strobe-ms must be positive");
  Config vc = resolve_variant(cfg, var);
  if (!opt.terrain_file.empty()) check_terrain_room(terrain, vc.sim, opt.terrain_file);
  ode_init_process();
  ode_init_thread();
  RunOptions ro;
  ro.trace_period_s = opt.strobe_ms / 1000.0;
  SimSetup su = sim_setup(vc, opt.foot[0]);
  su.jitter = start_jitter(vc, terrain.index, su.foot, su.variant);  // the batch's run, as it ran
  RunResult rr = simulate_run(terrain, su, ro);
  RunEvaluation ev = evaluate_run(rr.record, terrain, vc.eval);
  if (!opt.trace_file.empty()) {
    std::ostringstream t;
    write_trace_csv(t, rr.trace);
    write_output_file(trace_target, t.str());
  }
  if (!opt.svg_file.empty()) {
    std::string title = "terrain " + std::to_string(terrain.index) + " (" + terrain.terrain_class + "), foot " +
                        opt.foot + ", variant " + var.name + ": " + to_string(ev.run.outcome);
    write_output_file(svg_target, strobe_svg(terrain, rr.trace, opt.strobe_ms / 1000.0, title));
  }
  std::fputs(runs_csv_header().c_str(), stdout);
  std::fputs(format_csv(ev.run).c_str(), stdout);
  return 0;
}

}  // namespace hop
