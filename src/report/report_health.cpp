// report_health.cpp: the friction cone at the ground, a model-health section of report.html.
#include "report/report_health.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "eval/summary.h"
#include "report/report_parts.h"
#include "report/svg_chart.h"

namespace hop {

namespace {

using namespace report_page;

// the anti-slip layer holds the cone when the ground force leaves it in at most this share of the
// loaded time (the target the layer is measured against, docs/evaluation.md)
constexpr double kConeExcessBound = 0.01;
// runs listed as the worst of each label
constexpr std::size_t kWorstRuns = 3;

std::string share_cell(double v, bool mark) {
  if (!std::isfinite(v)) return "<td>\xE2\x80\x93</td>";
  std::string cell = fmt_fixed(100 * v, 2) + " %";
  return mark && v > kConeExcessBound ? "<td><b>" + cell + "</b></td>" : "<td>" + cell + "</td>";
}

// the runs of one label with the largest excess share, as "T0003 flat 4.1 %"
std::string worst_runs(const ReportData& d, const SummaryRow& s) {
  std::vector<const RunRow*> rows;
  for (const RunRow& r : d.runs)
    if (r.foot == s.foot && r.variant == s.variant && !is_sim_error(r) && std::isfinite(r.cone_excess_share))
      rows.push_back(&r);
  std::stable_sort(rows.begin(), rows.end(),
                   [](const RunRow* a, const RunRow* b) { return a->cone_excess_share > b->cone_excess_share; });
  std::string o;
  for (std::size_t i = 0; i < rows.size() && i < kWorstRuns; ++i) {
    if (i) o += ", ";
    o += terrain_label(d, rows[i]->terrain, rows[i]->terrain_class) + " " + fmt_fixed(100 * rows[i]->cone_excess_share, 1) + " %";
  }
  return o.empty() ? "\xE2\x80\x93" : html_escape(o);
}

}  // namespace

std::string cone_health_html(const ReportData& d, std::size_t max_variants) {
  using namespace report_page;
  // the variants shown: the first max_variants in config order (first appearance in runs.csv)
  std::vector<std::string> variants = variants_of(d.runs);
  if (variants.size() > max_variants) variants.resize(max_variants);
  std::string o = section_open("cone-health", "Model health: the friction cone at the ground",
      "Share of the loaded stance time (ground normal force above the touchdown load) in which the "
                  "ground force on the foot lay outside the anti-slip layer's own cone, |Ft| > K\xC2\xB7" "Fn with the "
                  "K the layer used at that instant; bold above 1 %, the share the layer is meant to stay under. "
                  "Out of reach: the share in which no hip torque within the actuator's limit could have held the "
                  "cone (the leg leaning outside it by more than the torque can turn the force back). Pooled over "
                  "the runs, weighted by their loaded time; sim errors left out; empty for a batch written before "
                  "these columns.");
  std::string rows;
  for (const SummaryRow& s : d.summary) {
    if (s.terrain_class != "all" || std::find(variants.begin(), variants.end(), s.variant) == variants.end()) continue;
    rows += "<tr><td>" + html_escape(run_label(s.foot, s.variant)) + "</td><td>" +
            std::to_string(s.runs - s.sim_errors) + "</td><td>" + std::to_string(s.hops) + "</td>" +
            share_cell(s.cone_excess_share, true) + share_cell(s.cone_infeasible_share, false) + "<td>" +
            worst_runs(d, s) + "</td></tr>\n";
  }
  if (rows.empty()) return o + empty_note("No runs.") + "</section>\n";
  o += "<div class=\"table-wrap\"><table class=\"cmp health\">\n<thead><tr><th>foot / variant</th><th>runs</th>"
       "<th>hops</th><th>outside the cone</th><th>out of reach</th><th>worst runs</th></tr></thead>\n<tbody>\n";
  return o + rows + "</tbody></table></div>\n</section>\n";
}

}  // namespace hop
