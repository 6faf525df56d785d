// report_boundary.cpp: the report's failure-boundary section — per terrain class, the
// fall rate at each difficulty level with its Wilson interval, the fitted logistic curve of each
// design, its d50 marked with the 95 % profile interval as a band, and the boundary table.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "eval/stats.h"
#include "eval/summary.h"
#include "report/report_html.h"
#include "report/svg_chart.h"

namespace hop {

namespace {

// the page stays bounded with many variants (docs/report.md): the first ones, in boundaries.csv order
constexpr std::size_t kMaxBoundaryVariants = 12;
// and at most this many d50 differences, in boundary_comparisons.csv order
constexpr std::size_t kMaxD50ComparisonRows = 200;

struct LevelCount {
  int n = 0, falls = 0;
};

/// Falls per difficulty of one (foot, variant, class); sim_error runs and unknown difficulties left out.
std::map<double, LevelCount> level_counts(const std::vector<RunRow>& runs, const BoundaryRow& b) {
  std::map<double, LevelCount> m;
  for (const RunRow& r : runs) {
    if (r.foot != b.foot || r.variant != b.variant || r.terrain_class != b.terrain_class) continue;
    if (is_sim_error(r) || !std::isfinite(r.difficulty)) continue;
    LevelCount& c = m[r.difficulty];
    ++c.n;
    if (is_fall(r)) ++c.falls;
  }
  return m;
}

std::string d50_text(const BoundaryRow& b) {
  if (!std::isfinite(b.d50)) return "\xE2\x80\x93";
  auto end = [](double v) { return std::isfinite(v) ? fmt_fixed(v, 2) : std::string("open"); };
  return fmt_fixed(b.d50, 2) + " [" + end(b.d50_low) + ", " + end(b.d50_high) + "]";
}

/// The chart of one class: every design's observed rates, fitted curve and d50 band.
std::string class_chart(const ReportData& d, const std::string& cls, const std::vector<const BoundaryRow*>& rows,
                        const std::vector<std::string>& variants) {
  // the legend (one entry per design) in rows between the tick labels and the axis title
  std::vector<LegendItem> legend;
  for (const BoundaryRow* b : rows) {
    const int vi = static_cast<int>(std::find(variants.begin(), variants.end(), b->variant) - variants.begin());
    legend.push_back({run_label(b->foot, b->variant), foot_colour(b->foot), LegendItem::Kind::line, {}, Marker::circle,
                      vi > 0});
  }
  constexpr double kPlotBottom = 220;  // view y of the plot's bottom edge
  const int legend_rows = SvgChart::legend_rows(420, 56, legend);
  const double bottom = 62 + 18.0 * legend_rows;  // tick labels, the legend's rows, the axis title
  SvgChart c("boundary-" + cls, 420, kPlotBottom + bottom, 56, 16, 40, bottom);
  c.set_x(-0.04, 1.04);
  c.set_y(0, 1);
  c.title(cls);
  c.x_axis("terrain difficulty d", {0, 0.2, 0.4, 0.6, 0.8, 1.0}, true);
  c.y_axis("runs that fall", {0, 0.25, 0.5, 0.75, 1.0}, true, 100, " %");
  double offset = -0.012 * static_cast<double>(rows.size() - 1) / 2;  // side by side at a level
  for (const BoundaryRow* b : rows) {
    const std::string colour = foot_colour(b->foot);
    const int vi = static_cast<int>(std::find(variants.begin(), variants.end(), b->variant) - variants.begin());
    const bool dashed = vi > 0;
    const std::string label = run_label(b->foot, b->variant);
    // d50 band: the profile interval as a shaded strip around 50 %, open ends to the edge
    if (std::isfinite(b->d50)) {
      double lo = std::isfinite(b->d50_low) ? std::max(-0.04, b->d50_low) : -0.04;
      double hi = std::isfinite(b->d50_high) ? std::min(1.04, b->d50_high) : 1.04;
      if (hi > lo)
        c.raw("<rect x=\"" + fmt_fixed(c.px(lo), 1) + "\" y=\"" + fmt_fixed(c.py(0.56), 1) + "\" width=\"" +
              fmt_fixed(c.px(hi) - c.px(lo), 1) + "\" height=\"" + fmt_fixed(c.py(0.44) - c.py(0.56), 1) +
              "\" fill=\"" + colour + "\" opacity=\"0.18\"><title>" +
              html_escape(label + ": d50 " + d50_text(*b)) + "</title></rect>\n");
      if (b->d50 >= -0.04 && b->d50 <= 1.04)
        c.polyline({{b->d50, 0.44}, {b->d50, 0.56}}, colour, 2.5);
    }
    // the fitted curve: logit p = slope (d - d50), with the lapse of a posterior
    if (std::isfinite(b->d50) && std::isfinite(b->slope)) {
      std::vector<std::pair<double, double>> pts;
      for (int i = 0; i <= 60; ++i) {
        double x = static_cast<double>(i) / 60.0;
        const double lapse = std::isfinite(b->lapse) ? b->lapse : 0.0;  // method psi: lapse / 2 at each end
        pts.push_back({x, 0.5 * lapse + (1 - lapse) / (1.0 + std::exp(-b->slope * (x - b->d50)))});
      }
      c.polyline(pts, colour, 1.5, dashed);
    }
    // observed fall rates per level, with Wilson 95 % whiskers
    for (const auto& [level, n] : level_counts(d.runs, *b)) {
      Interval w = wilson_interval(n.falls, n.n);
      double x = level + offset;
      c.whisker(x, w.low, w.high, 4, colour);
      c.point(x, static_cast<double>(n.falls) / n.n, Marker::circle, colour, 7,
              label + " at d " + fmt_fixed(level, 2) + ": " + std::to_string(n.falls) + " of " +
                  std::to_string(n.n) + " fall");
    }
    offset += 0.012;
  }
  c.legend(56, kPlotBottom + 44, legend);
  return c.str();
}

/// One row of the d50 differences: b − a with its interval; where the interval excludes 0 the
/// design whose boundary lies at harder terrain is named in its colour.
std::string difference_row(const D50ComparisonRow& r) {
  const std::string dash = "\xE2\x80\x93";
  auto num = [&dash](double v) { return std::isfinite(v) ? fmt_fixed(v, 2) : dash; };
  std::string verdict = "<td class=\"verdict same\">" + (std::isfinite(r.diff) ? "not told apart" : dash) + "</td>";
  if (r.diff_low > 0 || r.diff_high < 0) {
    const std::string& label = r.diff_high < 0 ? r.a : r.b;
    const std::string foot = label.substr(0, label.find('/'));
    verdict = "<td class=\"verdict better\" style=\"background:" + foot_tint(foot) + ";border-left:6px solid " +
              foot_colour(foot) + "\">" + html_escape(label) + "</td>";
  }
  const std::string diff =
      std::isfinite(r.diff) ? num(r.diff) + " [" + num(r.diff_low) + ", " + num(r.diff_high) + "]" : dash;
  return "<tr><td>" + html_escape(r.a) + "</td><td>" + html_escape(r.b) + "</td><td>" + html_escape(r.terrain_class) +
         "</td><td>" + std::to_string(r.terrains) + "</td><td>" + num(r.d50_a) + "</td><td>" + num(r.d50_b) +
         "</td><td>" + html_escape(diff) + "</td>" + verdict + "<td>" + html_escape(r.note) + "</td></tr>\n";
}

/// The designs' d50 differences (boundary_comparisons.csv) of the shown variants, in a fold.
std::string difference_table(const std::vector<D50ComparisonRow>& all_rows, const std::vector<std::string>& variants) {
  auto shown = [&variants](const std::string& label) {
    return std::find(variants.begin(), variants.end(), label.substr(label.find('/') + 1)) != variants.end();
  };
  std::vector<const D50ComparisonRow*> rows;
  int told = 0;
  for (const D50ComparisonRow& r : all_rows)
    if (shown(r.a) && shown(r.b) && rows.size() < kMaxD50ComparisonRows) {
      rows.push_back(&r);
      told += r.diff_low > 0 || r.diff_high < 0;
    }
  if (rows.empty()) return "";
  const bool psi = std::any_of(rows.begin(), rows.end(), [](const D50ComparisonRow* r) { return r->method == "psi"; });
  std::string o = "<details><summary>" +
                  html_escape("d50 differences between designs (" + std::to_string(rows.size()) + " rows, " +
                              std::to_string(told) + " with a 95 % interval that excludes 0)") +
                  "</summary>\n<p class=\"how\">" +
                  html_escape(std::string("b \xE2\x88\x92 a on the terrains of the class: ") +
                              (psi ? "the two posteriors' d50, the interval of their difference unpaired"
                                   : "the logistic fits' d50, the interval a paired bootstrap over the terrains") +
                              "; each interval on its own, not adjusted for the number of rows." +
                              (rows.size() < all_rows.size() ? " boundary_comparisons.csv has every row." : "")) +
                  "</p>\n<div class=\"table-wrap\"><table class=\"cmp\">\n<thead><tr><th>a</th><th>b</th>"
                  "<th>terrain class</th><th>terrains</th><th>d50 a</th><th>d50 b</th>"
                  "<th>b \xE2\x88\x92 a [95 % interval]</th><th>boundary at harder terrain</th><th>note</th></tr></thead>\n<tbody>\n";
  for (const D50ComparisonRow* r : rows) o += difference_row(*r);
  return o + "</tbody></table></div>\n</details>\n";
}

std::string boundary_table(const std::vector<BoundaryRow>& rows) {
  std::string o = "<table class=\"data\">\n<thead><tr><th>design</th><th>class</th><th>runs</th><th>falls</th>"
                  "<th>d50 [95 % interval]</th><th>slope (logit per unit d)</th><th>note</th></tr></thead>\n<tbody>\n";
  for (const BoundaryRow& b : rows)
    o += "<tr><td>" + html_escape(run_label(b.foot, b.variant)) + "</td><td>" + html_escape(b.terrain_class) +
         "</td><td>" + std::to_string(b.runs) + "</td><td>" + std::to_string(b.falls) + "</td><td>" +
         html_escape(d50_text(b)) + "</td><td>" + fmt_sig(b.slope, 3) + "</td><td>" + html_escape(b.note) +
         "</td></tr>\n";
  return o + "</tbody>\n</table>\n";
}

}  // namespace

std::string boundaries_html(const ReportData& d) {
  std::string o = "<section id=\"boundaries\">\n<h2>Failure boundaries</h2>\n<p class=\"how\">" +
                  html_escape("Per terrain class, the share of runs that fall at each difficulty level (dots, with "
                              "Wilson 95 % intervals), the logistic fit of each design (line) and its d50, the "
                              "difficulty at which half the runs fall (tick), with its 95 % profile-likelihood "
                              "interval (band). An empty d50 has its reason in the table: no falls, all falls, "
                              "separation (no level with both outcomes between the falls and the rest), too few "
                              "runs. boundaries.csv holds the table, boundary_comparisons.csv the differences "
                              "between designs (the fold below the table).") +
                  "</p>\n";
  if (std::any_of(d.boundaries.begin(), d.boundaries.end(), [](const BoundaryRow& b) { return b.method == "psi"; }))
    o += "<p class=\"how\">" +
         html_escape("Method psi (an adaptive batch, or batch.boundary_fit = \"posterior\"): d50 is the posterior "
                     "median over (d50, slope, lapse) with its 95 % credible interval, and the curve includes the "
                     "posterior lapse rate. An adaptive batch's difficulties were chosen round by round where they "
                     "tell most about each boundary. boundary_comparisons.csv then holds the differences of the "
                     "same posteriors, with unpaired 95 % intervals.") +
         "</p>\n";
  if (d.boundaries.empty())
    return o + "<p class=\"empty\">" +
           html_escape("No failure boundaries: the terrains have no difficulty levels (batch.levels = 0, or "
                       "terrain files).") +
           "</p>\n</section>\n";
  std::vector<std::string> classes, variants;
  for (const BoundaryRow& b : d.boundaries) {
    if (std::find(classes.begin(), classes.end(), b.terrain_class) == classes.end()) classes.push_back(b.terrain_class);
    if (std::find(variants.begin(), variants.end(), b.variant) == variants.end()) variants.push_back(b.variant);
  }
  std::sort(classes.begin(), classes.end(), class_order);
  const std::size_t all_variants = variants.size();
  if (variants.size() > kMaxBoundaryVariants) variants.resize(kMaxBoundaryVariants);
  auto shown = [&variants](const BoundaryRow& b) {
    return std::find(variants.begin(), variants.end(), b.variant) != variants.end();
  };
  if (all_variants > variants.size())
    o += "<p class=\"how\">" +
         html_escape("The first " + std::to_string(variants.size()) + " of the " + std::to_string(all_variants) +
                     " variants are shown; boundaries.csv has all of them.") +
         "</p>\n";
  o += "<div class=\"row\">\n";
  for (const std::string& cls : classes) {
    std::vector<const BoundaryRow*> rows;
    for (const BoundaryRow& b : d.boundaries)
      if (b.terrain_class == cls && shown(b)) rows.push_back(&b);
    o += class_chart(d, cls, rows, variants) + "\n";
  }
  std::vector<BoundaryRow> table;
  for (const BoundaryRow& b : d.boundaries)
    if (shown(b)) table.push_back(b);
  o += "</div>\n" + boundary_table(table) + difference_table(d.d50_comparisons, variants) + "</section>\n";
  return o;
}

}  // namespace hop
