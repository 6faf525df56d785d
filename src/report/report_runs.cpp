// report_runs.cpp: the sections of report.html that show runs one by one — stride return maps,
// backward hops, where falls happen, strobe pictures — and the terrains read from files.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "eval/csv.h"
#include "eval/summary.h"
#include "report/report_parts.h"

namespace hop::report_page {

namespace {

constexpr std::size_t kMaxFallSites = 2000;  // marks of the fall-site charts (bounds of the page, docs/report.md)

std::vector<LegendItem> fall_legend(const std::vector<FallSite>& sites) {
  std::vector<LegendItem> items;
  std::set<std::string> feet, causes;
  for (const FallSite& f : sites) {
    feet.insert(f.foot);
    causes.insert(f.cause);
  }
  for (const std::string& f : feet) {
    LegendItem it;
    it.label = "foot " + f;
    it.kind = LegendItem::Kind::marker;
    it.colour = foot_colour(f);
    items.push_back(it);
  }
  for (const std::string& c : causes) {
    LegendItem it;
    it.label = c.empty() ? "unknown" : c;
    it.kind = LegendItem::Kind::marker;
    it.colour = "#ffffff";
    it.marker = cause_marker(c);
    items.push_back(it);
  }
  return items;
}


}  // namespace

std::string return_maps_html(const ReportData& d) {
  std::string o = section_open("return-maps", "Stride return maps",
                               "Each point is one stride: its length against the next one's. A periodic gait "
                               "sits on a few points (period 1: on the dashed diagonal); a chaotic one spreads "
                               "along a curve. Per foot, the most regular run is shown beside the least regular.");
  std::vector<ReturnMapPick> picks = pick_return_map_runs(d.runs, d.strides);
  if (picks.empty()) return o + empty_note("No run has enough strides (at least 3) for a return map.") + "</section>\n";
  std::map<std::tuple<int, std::string, std::string>, std::vector<double>> lengths;
  for (const StrideRow& s : d.strides) lengths[{s.terrain, s.foot, s.variant}].push_back(s.length_m);
  o += "<div class=\"grid\">\n";
  int k = 0;
  for (const ReturnMapPick& p : picks) {
    const RunRow& r = p.run;
    const std::vector<double>& L = lengths[{r.terrain, r.foot, r.variant}];
    double lo = 1e300, hi = -1e300;
    for (double v : L)
      if (std::isfinite(v)) { lo = std::min(lo, v); hi = std::max(hi, v); }
    double pad = std::max(0.02, 0.08 * (hi - lo));
    std::vector<double> ticks = nice_ticks(lo - pad, hi + pad, 4);
    SvgChart c("return-map-" + std::to_string(k++), 300, 300, 56, 12, 34, 48);
    c.set_x(lo - pad, hi + pad);
    c.set_y(lo - pad, hi + pad);
    c.title(terrain_label(d, r.terrain, r.terrain_class) + " \xC2\xB7 " + label_of(r));
    c.x_axis("L\xE2\x82\x99 (m)", ticks, true);
    c.y_axis("L\xE2\x82\x99\xE2\x82\x8A\xE2\x82\x81 (m)", ticks, true);
    c.polyline({{lo - pad, lo - pad}, {hi + pad, hi + pad}}, "#999", 1.0, true);
    for (std::size_t i = 0; i + 1 < L.size(); ++i)
      c.point(L[i], L[i + 1], Marker::circle, foot_colour(r.foot), 5,
              "stride " + std::to_string(i) + ": " + fmt_fixed(L[i], 3) + " m, then " + fmt_fixed(L[i + 1], 3) + " m",
              0.55);
    std::string cap = p.kind;
    if (r.stride_period > 0) cap += " (period " + std::to_string(r.stride_period) + ")";
    cap += "; " + std::to_string(L.size()) + " strides, CV " + fmt_sig(r.stride_cv, 2);
    if (std::isfinite(r.stride_lyapunov)) cap += ", \xCE\xBB " + fmt_sig(r.stride_lyapunov, 2) + "/stride";
    cap += std::string("; ") + to_string(r.outcome);
    o += "<figure>" + c.str() + "<figcaption><span class=\"chip\" style=\"background:" + foot_colour(r.foot) +
         "\"></span>" + html_escape(cap) + "</figcaption></figure>\n";
  }
  o += "</div>\n</section>\n";
  return o;
}

std::string fall_sites_html(const ReportData& d) {
  std::string o = section_open("fall-sites", "Where falls happen",
                               "Each mark is one fall, coloured by foot, shaped by cause. Left: where along the "
                               "terrain and on what slope (positive = uphill). Right: the slope against the static "
                               "friction of the ground at that point; clusters show what kind of ground trips the "
                               "hopper.");
  if (d.fall_sites.empty()) {
    int falls = 0;
    for (const RunRow& r : d.runs) falls += is_fall(r) ? 1 : 0;
    return o + empty_note(falls == 0 ? "No falls in this batch." : "No fall could be placed on its terrain profile.") +
           "</section>\n";
  }
  double xmax = 1, smax = 5, mumax = 0.1;
  for (const FallSite& f : d.fall_sites) {
    xmax = std::max(xmax, f.x_m);
    smax = std::max(smax, std::fabs(f.slope_deg));
    mumax = std::max(mumax, f.mu_s);
  }
  double xmin = 0;
  for (const FallSite& f : d.fall_sites) xmin = std::min(xmin, f.x_m);
  std::vector<double> sticks = covering_ticks(-smax * 1.05, smax * 1.05, 6);
  double slo = sticks.front(), shi = sticks.back();
  std::vector<LegendItem> legend = fall_legend(d.fall_sites);
  const int rows = SvgChart::legend_rows(580, 64, legend);
  const double top = 54 + 18.0 * rows, H = 342 + 18.0 * rows;

  SvgChart a("fall-x", 580, H, 64, 16, top, 56);
  std::vector<double> xticks = covering_ticks(xmin, xmax * 1.02, 6);
  a.set_x(xticks.front(), xticks.back());
  a.set_y(slo, shi);
  a.title("Falls along the terrain");
  a.legend(64, 44, legend);
  a.x_axis("hip x at the fall (m)", xticks, true);
  a.y_axis("ground slope at the fall (deg)", sticks, true);
  a.polyline({{xticks.front(), 0.0}, {xticks.back(), 0.0}}, "#666", 1.0);

  SvgChart b("fall-friction", 580, H, 64, 16, top, 56);
  std::vector<double> muticks = covering_ticks(0, mumax * 1.08, 5);
  b.set_x(slo, shi);
  b.set_y(0, muticks.back());
  b.title("Slope and friction at the falls");
  b.legend(64, 44, legend);
  b.x_axis("ground slope at the fall (deg)", sticks, true);
  b.y_axis("static friction \xCE\xBCs at the fall", muticks, true);
  if (d.fall_sites.size() > kMaxFallSites)
    o += "<p class=\"how\">" +
         html_escape("The first " + std::to_string(kMaxFallSites) + " of " + std::to_string(d.fall_sites.size()) +
                     " falls (runs.csv order) are drawn.") +
         "</p>\n";
  for (std::size_t i = 0; i < d.fall_sites.size() && i < kMaxFallSites; ++i) {
    const FallSite& f = d.fall_sites[i];
    std::string tip = terrain_label(d, f.terrain, f.terrain_class) + ", " + run_label(f.foot, f.variant) + ": " +
                      (f.cause.empty() ? "fall" : f.cause) + " at x " + fmt_fixed(f.x_m, 2) + " m, slope " +
                      fmt_fixed(f.slope_deg, 1) + " deg, \xCE\xBCs " + fmt_fixed(f.mu_s, 2);
    a.point(f.x_m, f.slope_deg, cause_marker(f.cause), foot_colour(f.foot), 9, tip);
    b.point(f.slope_deg, f.mu_s, cause_marker(f.cause), foot_colour(f.foot), 9, tip);
  }
  return o + "<div class=\"row\">\n" + a.str() + "\n" + b.str() + "\n</div>\n</section>\n";
}


std::string strobe_html(const ReportData& d) {
  std::string o = section_open("strobe", "Strobe pictures of sample runs",
                               "The hopper's outline every 50 ms over the ground (as in Figure 2 of Nagle 1995): "
                               "red in stance, blue in flight; ground shaded by friction. Falls come first, each "
                               "over the seconds before it.");
  if (d.strobes.empty()) return o + empty_note("No strobe pictures (none requested, or no runs).") + "</section>\n";
  o += "<div class=\"strobes\">\n";
  for (const StrobePicture& s : d.strobes) {
    o += "<figure class=\"strobe-pic\">";
    if (!s.svg.empty()) o += inline_svg(s.svg);
    o += "<figcaption><span class=\"chip\" style=\"background:" + foot_colour(s.foot) + "\"></span>" +
         html_escape(s.caption) + (s.note.empty() ? "" : " \xE2\x80\x94 " + html_escape(s.note)) + "</figcaption></figure>\n";
  }
  o += "</div>\n</section>\n";
  return o;
}


// the terrains read with --terrain-file and their files (terrains.csv source); "" when none
std::string terrain_sources_html(const ReportData& d) {
  if (d.terrain_sources.empty()) return "";
  std::string o = section_open("terrain-sources", "Terrains read from files",
                               "These terrains come from profiles given with --terrain-file (terrains.csv column "
                               "source; their class is \"file\", their seed 0). The full paths are in config.toml, "
                               "batch.terrain_files, in the same order.");
  o += "<div class=\"table-wrap\"><table class=\"cmp sources\">\n<thead><tr><th>terrain</th><th>file</th></tr></thead>"
       "\n<tbody>\n";
  for (const auto& [terrain, source] : d.terrain_sources)
    o += "<tr><td>" + terrain_name(terrain) + "</td><td>" + html_escape(source) + "</td></tr>\n";
  return o + "</tbody></table></div>\n</section>\n";
}

// backward hops per label: strides whose next touchdown lands behind this one (runs.csv backward_hops)
std::string backward_hops_html(const ReportData& d, const std::vector<Label>& labels) {
  std::string o = section_open(
      "backward-hops", "Backward hops",
      "A backward hop is a stride of negative length: the next touchdown lands behind this one (strides.csv "
      "length_m < 0; runs.csv backward_hops). They are real, not a measurement error: either the hopper hops "
      "backwards, its body moving back too (all the long ones, down to about -2 m), or, slowed to a near stop, "
      "it places its foot behind the last touchdown in a short braking step (docs/evaluation.md, \"Backward "
      "hops\"). They count in the stride statistics as they are.");
  std::map<std::tuple<int, std::string, std::string>, double> shortest;
  for (const StrideRow& s : d.strides) {
    auto [it, fresh] = shortest.emplace(std::make_tuple(s.terrain, s.foot, s.variant), s.length_m);
    if (!fresh) it->second = std::min(it->second, s.length_m);
  }
  o += "<div class=\"table-wrap\"><table class=\"cmp backward\">\n<thead><tr><th>foot / variant</th><th>runs</th>"
       "<th>hops</th><th>backward hops</th><th>per 100 hops</th><th>runs with one</th><th>longest backward hop</th>"
       "<th>in</th></tr></thead>\n<tbody>\n";
  const std::string dash = "\xE2\x80\x93";
  for (const Label& l : labels) {
    long long runs = 0, hops = 0, backward = 0, with = 0;
    bool known = true;
    const RunRow* worst = nullptr;
    double worst_len = 0;
    for (const RunRow& r : d.runs) {
      if (r.foot != l.foot || r.variant != l.variant || is_sim_error(r)) continue;
      ++runs;
      hops += r.hops;
      if (r.backward_hops < 0) known = false;
      else backward += r.backward_hops, with += r.backward_hops > 0;
      auto it = shortest.find({r.terrain, r.foot, r.variant});
      if (it != shortest.end() && it->second < worst_len) worst_len = it->second, worst = &r;
    }
    o += "<tr><td>" + html_escape(l.text()) + "</td><td>" + std::to_string(runs) + "</td><td>" + std::to_string(hops) +
         "</td><td>" + (known ? std::to_string(backward) : dash) + "</td><td>" +
         (known && hops > 0 ? fmt_fixed(100.0 * static_cast<double>(backward) / static_cast<double>(hops), 2) : dash) +
         "</td><td>" + (known ? std::to_string(with) : dash) + "</td><td>" +
         (worst ? fmt_fixed(worst_len, 3) + " m" : dash) + "</td><td>" +
         (worst ? html_escape(terrain_label(d, worst->terrain, worst->terrain_class)) : dash) + "</td></tr>\n";
  }
  return o + "</tbody></table></div>\n</section>\n";
}

}  // namespace hop::report_page
