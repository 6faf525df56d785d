// report_tune.cpp: the page of `hopbench tune` (report_tune.h).
#include "report/report_tune.h"

#include <algorithm>

#include "report/report_html.h"
#include "report/svg_chart.h"

namespace hop {

namespace {

// a legend line (or, with its kind changed, a marker)
LegendItem line_item(const std::string& label, const std::string& colour, bool dashed = false) {
  LegendItem it;
  it.label = label;
  it.colour = colour;
  it.kind = LegendItem::Kind::line;
  it.dashed = dashed;
  return it;
}

// Okabe–Ito and greys, for up to ten parameter paths (then repeating)
const char* const kPathColours[] = {"#E69F00", "#56B4E9", "#009E73", "#F0E442", "#0072B2",
                                    "#D55E00", "#CC79A7", "#000000", "#999999", "#666666"};

std::string objective_chart(const TuneReportFoot& f) {
  SvgChart c("tune-objective-" + f.foot, 640, 320, 64, 16, 40, 76);
  const double n = static_cast<double>(f.objective.size());
  double hi = 0;
  for (double y : f.objective) hi = std::max(hi, y);
  c.set_x(0.5, n + 0.5);
  c.set_y(0, hi > 0 ? hi : 1);
  c.title("Foot " + f.foot + ": objective against evaluations");
  c.x_axis("evaluation", nice_ticks(1, n, 8));
  c.y_axis("objective", nice_ticks(0, hi > 0 ? hi : 1));
  std::vector<std::pair<double, double>> best;
  double so_far = 0;
  for (std::size_t i = 0; i < f.objective.size(); ++i) {
    const double x = static_cast<double>(i + 1);
    so_far = i == 0 ? f.objective[i] : std::min(so_far, f.objective[i]);
    best.push_back({x, so_far});
    c.point(x, f.objective[i], i == f.best ? Marker::diamond : Marker::circle, foot_colour(f.foot), i == f.best ? 9 : 5,
            "evaluation " + std::to_string(i + 1) + ": " + fmt_sig(f.objective[i], 4));
  }
  c.polyline(best, foot_colour(f.foot), 1.5, true);
  LegendItem marks = line_item("evaluation", foot_colour(f.foot));
  marks.kind = LegendItem::Kind::marker;
  c.legend(c.plot_left(), 304, {marks, line_item("best so far", foot_colour(f.foot), true)});
  return c.str();
}

std::string paths_chart(const TuneReportFoot& f) {
  std::vector<LegendItem> legend;
  for (std::size_t k = 0; k < f.keys.size(); ++k)
    legend.push_back(line_item(f.keys[k], kPathColours[k % std::size(kPathColours)]));
  const int rows = SvgChart::legend_rows(640, 64, legend);
  SvgChart c("tune-paths-" + f.foot, 640, 300 + 18.0 * rows, 64, 16, 40, 56 + 18.0 * rows);
  const double n = static_cast<double>(f.objective.size());
  c.set_x(0.5, n + 0.5);
  c.set_y(0, 1);
  c.title("Foot " + f.foot + ": each parameter's path (0 = lower bound, 1 = upper)");
  c.x_axis("evaluation", nice_ticks(1, n, 8));
  c.y_axis("place in its bounds", nice_ticks(0, 1, 5));
  for (std::size_t k = 0; k < f.keys.size(); ++k) {
    std::vector<std::pair<double, double>> pts;
    for (std::size_t i = 0; i < f.units.size(); ++i) pts.push_back({static_cast<double>(i + 1), f.units[i][k]});
    c.polyline(pts, legend[k].colour, 1.2);
  }
  c.legend(64, 284, legend);
  return c.str();
}

std::string foot_tables(const TuneReportFoot& f) {
  std::string o = "<table>\n<tr><th>key</th><th>best value</th></tr>\n";
  for (std::size_t k = 0; k < f.keys.size(); ++k)
    o += "<tr><td><code>" + html_escape(f.keys[k]) + "</code></td><td>" + fmt_sig(f.best_values[k], 5) + "</td></tr>\n";
  o += "</table>\n";
  const ComparisonRow& h = f.held_out;
  o += "<table>\n<tr><th>held-out terrains</th><th>default fails</th><th>tuned fails</th><th>only default</th>"
       "<th>only tuned</th><th>McNemar p</th><th>verdict</th></tr>\n<tr><td>" +
       std::to_string(f.held_out_runs) + "</td><td>" + std::to_string(f.default_failures) + "</td><td>" +
       std::to_string(f.tuned_failures) + "</td><td>" + std::to_string(h.a_only_falls) + "</td><td>" +
       std::to_string(h.b_only_falls) + "</td><td>" + fmt_sig(h.p_exact, 3) + "</td><td>" +
       html_escape(h.verdict == "b_better" ? "tuned better" : h.verdict == "a_better" ? "default better" : "no difference") +
       "</td></tr>\n</table>\n";
  for (const std::string& w : f.warnings) o += "<p class=\"warning\">" + html_escape(w) + "</p>\n";
  return o;
}

}  // namespace

std::string tune_section_html(const std::vector<TuneReportFoot>& feet, const std::string& optimizer, int budget) {
  std::string o = "<section id=\"tune\">\n<h2>Each foot at its own tuning</h2>\n<p>" + html_escape(optimizer) +
                  ", at most " + std::to_string(budget) +
                  " evaluations per foot, each a batch of the same training terrains; the held-out terrains "
                  "(another seed) compare the config as given with the foot's best (paired by terrain; failures "
                  "are falls and sim errors). Each foot's batches are in FOOT/evals, its held-out batch with its "
                  "own report in FOOT/validation.</p>\n";
  for (const TuneReportFoot& f : feet) {
    if (f.objective.empty()) continue;
    o += "<h3>Foot " + html_escape(f.foot) + "</h3>\n" + objective_chart(f) + "\n" + paths_chart(f) + "\n" +
         foot_tables(f);
  }
  return o + "</section>\n";
}

std::string tune_report_html(const std::vector<TuneReportFoot>& feet, const std::string& optimizer, int budget) {
  std::string o = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                  "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                  "<title>hopbench tune</title>\n<style>";
  o += report_css();
  o += "</style>\n</head>\n<body>\n<main>\n<h1>hopbench tune</h1>\n";
  o += tune_section_html(feet, optimizer, budget);
  o += "<footer>Written by hopbench tune from its evaluations (tune.csv); hover a mark for its numbers.</footer>\n";
  return o + "</main>\n</body>\n</html>\n";
}

}  // namespace hop
