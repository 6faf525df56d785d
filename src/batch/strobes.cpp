// strobes.cpp: the strobe pictures of report.html — sample runs re-simulated exactly as the batch ran
// them and drawn over a window — and write_report, which hands them to the report.
#include <algorithm>
#include <cmath>

#include "batch/adaptive.h"
#include "batch/batch.h"
#include "batch/batch_files.h"
#include "batch/verify.h"
#include "util/files.h"
#include "eval/summary.h"
#include "report/report_html.h"
#include "report/strobe_svg.h"
#include "terrain/terrain_io.h"

namespace hop {

namespace {

// `source`: the file the terrain was read from ("" for a generated terrain)
std::string caption_of(const RunRow& r, const std::string& source) {
  char name[32];
  std::snprintf(name, sizeof name, "T%04d", r.terrain);
  const std::string outcome = to_string(r.outcome), cause = to_string(r.fall_cause);
  std::string c = std::string(name) + " (" + r.terrain_class + (source.empty() ? "" : " " + source) + "), foot " +
                  r.foot + ", variant " + r.variant + ": " + outcome;
  if (!cause.empty() && cause != outcome) c += " (" + cause + ")";
  if (std::isfinite(r.fall_time_s) && (is_fall(r) || is_sim_error(r))) {
    char b[64];
    std::snprintf(b, sizeof b, " at %.2f s, x %.2f m", r.fall_time_s, r.fall_x_m);
    c += b;
  }
  return c;
}

int index_of(const std::vector<std::string>& v, const std::string& s) {
  auto it = std::find(v.begin(), v.end(), s);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}

}  // namespace

std::vector<StrobePicture> strobe_pictures(const std::string& dir, const std::vector<RunRow>& runs,
                                           const ReportOptions& opt) {
  std::vector<StrobePicture> out;
  std::vector<RunRow> picks = pick_strobe_runs(runs, std::clamp(opt.strobe_runs, 0, 100));
  if (picks.empty()) return out;
  // the batch as it ran: resolved config, plan, variant configs
  BatchPlan plan;
  Config cfg;
  std::string plan_error;
  try {
    cfg = load_config(dir + "/config.toml");
    plan = make_plan(with_terrain_copies(cfg, dir));  // the profiles it ran on: its own copies
    load_chosen_difficulties(plan, dir);
  } catch (const std::exception& e) {
    plan_error = std::string("cannot re-simulate: ") + e.what();
  }
  ode_init_process();
  ode_init_thread();
  const double window = opt.strobe_window_s > 0 ? opt.strobe_window_s : 4.0;
  const double strobe_period = 0.05;
  for (const RunRow& r : picks) {
    StrobePicture p;
    const bool from_file = plan_error.empty() && plan.from_files && r.terrain >= 0 &&
                           static_cast<std::size_t>(r.terrain) < cfg.batch.terrain_files.size();
    p.caption = caption_of(r, from_file ? terrain_source_cell(cfg.batch.terrain_files[static_cast<std::size_t>(r.terrain)]) : "");
    p.foot = r.foot;
    if (!plan_error.empty()) {
      p.note = plan_error;
      out.push_back(p);
      continue;
    }
    int v = -1;
    for (std::size_t k = 0; k < plan.variant_configs.size(); ++k)
      if (plan.variant_configs[k].variants.front().name == r.variant) v = static_cast<int>(k);
    if (v < 0 || index_of(plan.feet, r.foot) < 0 || r.terrain < 0 || r.terrain >= plan.terrain_count ||
        r.foot.size() != 1) {
      p.note = "not in this batch's config (terrain, foot or variant unknown)";
      out.push_back(p);
      continue;
    }
    try {
      Terrain t = plan.terrain(r.terrain);
      RunOptions ro;
      ro.trace_period_s = strobe_period;
      RunResult rr = simulate_run(t, plan.setup({r.terrain, index_of(plan.feet, r.foot), v}), ro);
      // the window: the seconds before the fall (or error), else the first seconds
      double t_end = rr.trace.empty() ? 0 : rr.trace.back().t;
      bool ended_early = is_fall(r) || is_sim_error(r);
      double lo = ended_early ? std::max(0.0, t_end - window) : (rr.trace.empty() ? 0 : rr.trace.front().t);
      double hi = ended_early ? t_end : lo + window;
      std::vector<TraceSample> part;
      for (const TraceSample& s : rr.trace)
        if (s.t >= lo - 1e-9 && s.t <= hi + 1e-9) part.push_back(s);
      if (part.empty()) {
        p.note = "the re-simulated run has no trace samples";
      } else {
        char title[160];
        std::snprintf(title, sizeof title, "%.2f s to %.2f s", part.front().t, part.back().t);
        p.svg = strobe_svg(t, part, strobe_period, p.caption, strobe_end_of(r));
        p.note = title;
      }
      if (std::fabs(rr.record.end.sim_time_s - r.sim_time_s) > 0.01)
        p.note += (p.note.empty() ? "" : "; ") + std::string("the re-simulation ended at a different time than runs.csv");
    } catch (const std::exception& e) {
      p.note = std::string("re-simulation failed: ") + e.what();
    }
    out.push_back(p);
  }
  return out;
}

void write_report(const std::string& dir) {
  ReportOptions opt;
  ReportData d = read_report_data(dir);
  if (opt.strobe_runs > 0) d.strobes = strobe_pictures(dir, d.runs, opt);
  write_file_atomic(dir + "/report.html", report_html(d));
}

}  // namespace hop
