// report_html.cpp: report.html — the page and its sections, drawn from ReportData.
#include "report/report_html.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "eval/csv.h"
#include "eval/regression.h"
#include "eval/summary.h"
#include "report/report_parts.h"
#include "report/report_health.h"
#include "report/svg_chart.h"
#include "terrain/terrain_io.h"

namespace hop {

namespace {

using namespace report_page;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// peak ground force the leg, spring and thrust are sized to stay under (docs/controller.md), body weights
constexpr double kPeakForceBoundBw = 6.0;

// bounds of the page, whatever the batch (docs/report.md; kMaxChartVariants in report_parts.h)
constexpr std::size_t kMaxComparisonRows = 200;      // rows of each comparisons table (smallest p_holm)
constexpr std::size_t kMaxListedVariants = 20;       // variant names in the page's lead line
constexpr std::size_t kMaxConfigBytes = 256 * 1024;  // of config.toml shown on the page

// what a comparison of two batches of this size can flag (the line run and compare print), as a
// warning when it is coarse: a batch that cannot see a change says so on its page
std::string detectable_rise_html(const ReportData& d, std::size_t terrains, std::size_t labels) {
  if (terrains == 0 || labels == 0) return "";
  std::string line = describe_detectable_rise(static_cast<int>(terrains), static_cast<int>(labels), d.alpha,
                                              kDefaultRegressionMargin);
  if (!line.empty() && line.back() == '\n') line.pop_back();
  const bool warning = line.rfind("warning: ", 0) == 0;
  if (warning) line.erase(0, 9);
  line[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(line[0])));
  return std::string("<p class=\"") + (warning ? "detectable warn" : "detectable") + "\">" +
         (warning ? "<strong>Too small to see a change:</strong> " : "") + html_escape(line) +
         " (hopbench compare, docs/evaluation.md).</p>\n";
}

std::string header_html(const ReportData& d) {
  std::string o = "<header>\n<h1>hopbench report</h1>\n";
  // one line of batch totals from runs.csv
  std::set<int> terrains;
  std::set<std::string> feet;
  int falls = 0, errors = 0;
  for (const RunRow& r : d.runs) {
    terrains.insert(r.terrain);
    feet.insert(r.foot);
    falls += is_fall(r) ? 1 : 0;
    errors += is_sim_error(r) ? 1 : 0;
  }
  std::string feet_s, var_s;
  for (const std::string& f : feet) feet_s += (feet_s.empty() ? "" : ", ") + f;
  const std::vector<std::string> variants = variants_of(d.runs);
  for (std::size_t i = 0; i < variants.size() && i < kMaxListedVariants; ++i)
    var_s += (var_s.empty() ? "" : ", ") + variants[i];
  if (variants.size() > kMaxListedVariants)
    var_s += " and " + std::to_string(variants.size() - kMaxListedVariants) + " more";
  o += "<p class=\"lead\">" + std::to_string(d.runs.size()) + " runs on " + std::to_string(terrains.size()) +
       " terrains; feet " + html_escape(feet_s.empty() ? "none" : feet_s) + "; variants " +
       html_escape(var_s.empty() ? "none" : var_s) + "; " + std::to_string(falls) + " falls, " +
       std::to_string(errors) + " simulation errors.</p>\n";
  o += detectable_rise_html(d, terrains.size(), feet.size() * variants.size());
  if (variants.size() > kMaxChartVariants)
    o += "<p class=\"lead\">" +
         html_escape("The per-variant charts and tables show the first " + std::to_string(kMaxChartVariants) +
                     " of the " + std::to_string(variants.size()) +
                     " variants (config order); summary.csv and comparisons.csv have all of them.") +
         "</p>\n";
  if (!d.facts.empty()) {
    o += "<dl class=\"facts\">\n";
    for (const auto& [k, v] : d.facts)
      o += "<div><dt>" + html_escape(k) + "</dt><dd>" + html_escape(v) + "</dd></div>\n";
    o += "</dl>\n";
  }
  // the feet's colours, once for the whole page
  o += "<p class=\"key\">Colours: ";
  for (const FootInfo& f : kFeet)
    o += "<span class=\"chip\" style=\"background:" + std::string(f.colour) + "\"></span>foot " + f.letter + " ";
  o += "&#8212; variants are told apart by fill: solid, hatched, dotted, cross-hatched.</p>\n";
  if (!d.warnings.empty()) {
    o += "<ul class=\"warnings\">\n";
    for (const std::string& w : d.warnings) o += "<li>" + html_escape(w) + "</li>\n";
    o += "</ul>\n";
  }
  if (!d.config_toml.empty()) {
    const bool cut = d.config_toml.size() > kMaxConfigBytes;
    o += "<details><summary>config.toml (the resolved config" +
         std::string(cut ? ", its first " + std::to_string(kMaxConfigBytes / 1024) + " KiB" : "") +
         ")</summary><pre>" + html_escape(cut ? d.config_toml.substr(0, kMaxConfigBytes) : d.config_toml) +
         (cut ? "\n[... the rest is in config.toml]" : "") + "</pre></details>\n";
  }
  o += "</header>\n";
  return o;
}

std::vector<std::string> classes_all_first(const std::vector<SummaryRow>& rows) {
  std::vector<std::string> cls;
  for (const SummaryRow& s : rows)
    if (std::find(cls.begin(), cls.end(), s.terrain_class) == cls.end()) cls.push_back(s.terrain_class);
  std::sort(cls.begin(), cls.end(), [](const std::string& a, const std::string& b) {
    if ((a == "all") != (b == "all")) return a == "all";
    return a < b;
  });
  return cls;
}

std::string fall_rate_html(const ReportData& d, const std::vector<Label>& labels) {
  std::string o = section_open("fall-rate", "Fall rate by terrain class",
                               "Share of runs that fell (or stalled), per foot and variant; whiskers are the "
                               "Wilson 95 % interval, the figure above each bar is falls/runs. Non-overlapping "
                               "whiskers suggest a real difference; the comparisons table tests it.");
  std::vector<std::string> classes = classes_all_first(d.summary);
  if (classes.empty() || labels.empty()) return o + empty_note("No runs.") + "</section>\n";
  const double W = 1180;
  std::vector<LegendItem> legend = label_legend(labels);
  const int rows = SvgChart::legend_rows(W, 64, legend);
  SvgChart c("fall-rate", W, 382 + 18.0 * rows, 64, 16, 54 + 18.0 * rows, 56);
  double ymax = 0.05;
  for (const SummaryRow& s : d.summary)
    if (std::isfinite(s.fall_ci_high)) ymax = std::max(ymax, s.fall_ci_high);
  std::vector<double> ticks = covering_ticks(0, std::min(1.0, ymax * 1.08), 5);
  double ytop = ticks.empty() ? 1.0 : std::min(1.0, ticks.back());
  while (ticks.size() > 1 && ticks.back() > ytop + 1e-12) ticks.pop_back();
  c.set_x(-0.5, static_cast<double>(classes.size()) - 0.5);
  c.set_y(0, ytop);
  c.title("Fall rate (95 % Wilson interval)");
  c.legend(64, 44, legend);
  c.y_axis("fall rate (% of runs)", ticks, true, 100.0);
  const double group = 0.8, slot = group / static_cast<double>(labels.size());
  const double slot_px = slot * (c.plot_right() - c.plot_left()) / static_cast<double>(classes.size());
  const double bar_px = std::max(2.0, slot_px * 0.8);
  std::vector<std::pair<double, std::string>> cats;
  for (std::size_t g = 0; g < classes.size(); ++g) {
    int runs_in_class = 0;
    for (std::size_t li = 0; li < labels.size(); ++li) {
      const SummaryRow* s = find_summary(d.summary, labels[li].foot, labels[li].variant, classes[g]);
      if (!s) continue;
      runs_in_class = std::max(runs_in_class, s->runs);
      double x = static_cast<double>(g) - group / 2 + slot * (static_cast<double>(li) + 0.5);
      std::string tip = labels[li].text() + ", " + classes[g] + ": " + std::to_string(s->falls) + " falls / " +
                        std::to_string(s->runs - s->sim_errors) + " runs = " + pct(s->fall_rate) +
                        " (95 % CI " + pct(s->fall_ci_low) + " to " + pct(s->fall_ci_high) + ")";
      if (s->sim_errors > 0) tip += "; " + std::to_string(s->sim_errors) + " sim errors left out";
      c.bar(x, bar_px, 0, s->fall_rate, labels[li].style(), tip);
      c.whisker(x, s->fall_ci_low, s->fall_ci_high, std::min(10.0, bar_px * 0.6), "#222");
      if (bar_px >= 16 && std::isfinite(s->fall_ci_high))
        c.text(c.px(x), c.py(s->fall_ci_high) - 4, std::to_string(s->falls) + "/" +
               std::to_string(s->runs - s->sim_errors), "middle", bar_px >= 26 ? 10 : 8);
    }
    cats.emplace_back(static_cast<double>(g), classes[g] + " \xC2\xB7 " + std::to_string(runs_in_class) + " runs each");
  }
  c.x_categories(cats);
  c.x_label("terrain class");
  return o + "<div class=\"wide\">" + c.str() + "</div>\n</section>\n";
}

// one bar per label of class "all"
std::string label_bar_chart(const std::string& id, const std::string& title, const std::string& ylabel,
                            const std::vector<Label>& labels, const std::vector<SummaryRow>& summary,
                            double (*value)(const SummaryRow&), double scale, const std::string& unit) {
  SvgChart c(id, 580, 340, 64, 16, 40, labels.size() > 6 ? 84 : 56);
  double ymax = 0;
  for (const Label& l : labels)
    if (const SummaryRow* s = find_summary(summary, l.foot, l.variant, "all"))
      if (std::isfinite(value(*s))) ymax = std::max(ymax, value(*s));
  if (!(ymax > 0)) ymax = 1.0 / scale;
  // a share's axis ends at 100 % at most (covering ticks of 1.1 would run to 150 %)
  const double top = unit == " %" ? std::min(ymax * 1.1, 1.0) : ymax * 1.1;
  std::vector<double> ticks = covering_ticks(0, top, 5);
  c.set_x(-0.5, static_cast<double>(labels.size()) - 0.5);
  c.set_y(0, ticks.empty() ? ymax : ticks.back());
  c.title(title);
  c.y_axis(ylabel, ticks, true, scale);
  std::vector<std::pair<double, std::string>> cats;
  const double bar_px = std::min(60.0, 0.7 * (c.plot_right() - c.plot_left()) / static_cast<double>(labels.size()));
  for (std::size_t i = 0; i < labels.size(); ++i) {
    cats.emplace_back(static_cast<double>(i), labels[i].text());
    const SummaryRow* s = find_summary(summary, labels[i].foot, labels[i].variant, "all");
    if (!s) continue;
    double v = value(*s);
    // the hover text has three digits; the bar's label reads as the tables write a share (pct), not
    // 0.0100 % beside a table's 0.0 %
    const std::string exact = fmt_sig(v * scale, 3) + unit;
    const std::string shown = unit == " %" ? pct(v) : exact;
    c.bar(static_cast<double>(i), bar_px, 0, v, labels[i].style(),
          labels[i].text() + ": " + exact + " over " + std::to_string(s->hops) + " hops");
    if (std::isfinite(v)) c.text(c.px(static_cast<double>(i)), c.py(v) - 5, shown, "middle", 11);
    else c.text(c.px(static_cast<double>(i)), c.plot_bottom() - 6, "no hops", "middle", 11, "fill=\"#666\"");
  }
  c.x_categories(cats, labels.size() > 6);
  c.x_label("foot / variant (all terrains)");
  return c.str();
}

std::string slips_html(const ReportData& d, const std::vector<Label>& labels) {
  std::string o = section_open("slips", "Slips, touchdown skids and torque-limited stances",
                               "Left: stance slips per 100 hops — slipping that starts once the leg carries the "
                               "body's weight, what the anti-slip constraint is about. Middle: touchdown skids per "
                               "100 hops — slipping that starts before, as the foot lands moving and the leg "
                               "force builds up. Right: share of stances in which the anti-slip constraint "
                               "clipped the balance torque for 50 ms or more in all. All over all terrains, sim errors left out; fewer "
                               "slips with more clipping is the anti-slip layer doing its job.");
  if (labels.empty()) return o + empty_note("No runs.") + "</section>\n";
  o += "<div class=\"row\">\n";
  o += label_bar_chart("slips-per-hop", "Stance slips per 100 hops", "slip events per 100 hops", labels, d.summary,
                       [](const SummaryRow& s) { return s.slips_per_100_hops; }, 1.0, "");
  o += "\n";
  o += label_bar_chart("skids-per-hop", "Touchdown skids per 100 hops", "skid events per 100 hops", labels,
                       d.summary, [](const SummaryRow& s) { return s.skids_per_100_hops; }, 1.0, "");
  o += "\n";
  o += label_bar_chart("torque-limited", "Torque-limited stances", "torque-limited stances (% of hops)", labels,
                       d.summary, [](const SummaryRow& s) { return s.torque_limited_share; }, 100.0, " %");
  o += "\n</div>\n</section>\n";
  return o;
}

// the peak ground force of one label's runs (sim errors left out): lowest and highest run
struct PeakRange {
  double low = kNaN, high = kNaN;
  int runs = 0;              ///< runs with a peak
  const RunRow* top = nullptr;  ///< the run of the highest peak
};

PeakRange peak_range(const std::vector<RunRow>& runs, const Label& l) {
  PeakRange p;
  for (const RunRow& r : runs) {
    if (r.foot != l.foot || r.variant != l.variant || is_sim_error(r) || !std::isfinite(r.peak_force_bw)) continue;
    ++p.runs;
    if (!(p.low <= r.peak_force_bw)) p.low = r.peak_force_bw;
    if (!(p.high >= r.peak_force_bw)) p.high = r.peak_force_bw, p.top = &r;
  }
  return p;
}

// peak ground force per label: bar = median run, whisker = lowest to highest run, dashed = the
// model's design bound
std::string peak_force_chart(const ReportData& d, const std::vector<Label>& labels) {
  SvgChart c("peak-force", 580, 340, 64, 16, 40, labels.size() > 6 ? 84 : 56);
  double ymax = kPeakForceBoundBw;
  for (const Label& l : labels) {
    PeakRange p = peak_range(d.runs, l);
    if (std::isfinite(p.high)) ymax = std::max(ymax, p.high);
  }
  std::vector<double> ticks = covering_ticks(0, ymax * 1.08, 5);
  c.set_x(-0.5, static_cast<double>(labels.size()) - 0.5);
  c.set_y(0, ticks.back());
  c.title("Peak ground force (dashed: " + fmt_fixed(kPeakForceBoundBw, 0) + " \xC3\x97 weight)");
  c.y_axis("peak normal force / weight", ticks, true);
  c.polyline({{-0.5, kPeakForceBoundBw}, {static_cast<double>(labels.size()) - 0.5, kPeakForceBoundBw}}, "#b00000",
             1.2, true);
  std::vector<std::pair<double, std::string>> cats;
  const double bar_px = std::min(60.0, 0.7 * (c.plot_right() - c.plot_left()) / static_cast<double>(labels.size()));
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double x = static_cast<double>(i);
    cats.emplace_back(x, labels[i].text());
    const SummaryRow* s = find_summary(d.summary, labels[i].foot, labels[i].variant, "all");
    const PeakRange p = peak_range(d.runs, labels[i]);
    if (!s || !std::isfinite(s->peak_force_bw)) {
      c.text(c.px(x), c.plot_bottom() - 6, "no data", "middle", 11, "fill=\"#666\"");
      continue;
    }
    c.bar(x, bar_px, 0, s->peak_force_bw, labels[i].style(),
          labels[i].text() + ": median run " + fmt_sig(s->peak_force_bw, 3) + " weights; runs " +
              fmt_sig(p.low, 3) + " to " + fmt_sig(p.high, 3) + " (" + std::to_string(p.runs) + " runs)");
    if (std::isfinite(p.low)) c.whisker(x, p.low, p.high, std::min(10.0, bar_px * 0.6), "#222");
    c.text(c.px(x) + bar_px / 2 + 2, c.py(s->peak_force_bw) + 4, fmt_sig(s->peak_force_bw, 3), "start", 10);
  }
  c.x_categories(cats, labels.size() > 6);
  c.x_label("foot / variant (all terrains)");
  return c.str();
}

// the exact numbers of the health charts, one row per label
std::string health_table(const ReportData& d, const std::vector<Label>& labels) {
  std::string o = "<div class=\"table-wrap\"><table class=\"cmp health\">\n<thead><tr><th>foot / variant</th>"
                  "<th>runs</th><th>hops</th><th>stop stances</th><th>stop-stance share</th>"
                  "<th>peak force, median run</th><th>peak force, highest run</th><th>highest in</th></tr></thead>\n"
                  "<tbody>\n";
  for (const Label& l : labels) {
    const SummaryRow* s = find_summary(d.summary, l.foot, l.variant, "all");
    if (!s) continue;
    long long stops = 0;
    for (const RunRow& r : d.runs)
      if (r.foot == l.foot && r.variant == l.variant && !is_sim_error(r)) stops += r.stop_stances;
    const PeakRange p = peak_range(d.runs, l);
    std::string where = p.top ? terrain_name(p.top->terrain) + " " + p.top->terrain_class + " (" + to_string(p.top->outcome) + ")"
                              : "\xE2\x80\x93";
    o += "<tr><td>" + html_escape(l.text()) + "</td><td>" + std::to_string(s->runs - s->sim_errors) + "</td><td>" +
         std::to_string(s->hops) + "</td><td>" + std::to_string(stops) + "</td><td>" + pct(s->stop_stance_share) +
         "</td><td>" + fmt_fixed(s->peak_force_bw, 2) + "</td><td>" + fmt_fixed(p.high, 2) + "</td><td>" +
         html_escape(where) + "</td></tr>\n";
  }
  return o + "</tbody></table></div>\n";
}

std::string model_health_html(const ReportData& d, const std::vector<Label>& labels) {
  std::string o = section_open("model-health", "Model health",
                               "Left: share of stances in which the leg reached the end of its travel (the bumper, "
                               "or the stop without one); a leg sized for the hopper stays well inside its travel, "
                               "so this should be a few per cent at most. Right: peak ground normal force on the "
                               "foot in body weights — bar: the median run's peak, whisker: lowest to highest run, "
                               "dashed: the bound the model is sized for. Sim errors left out; the table has the "
                               "exact numbers.");
  if (labels.empty()) return o + empty_note("No runs.") + "</section>\n";
  o += "<div class=\"row\">\n";
  o += label_bar_chart("stop-stances", "Stances at the end of leg travel", "stop stances (% of hops)", labels,
                       d.summary, [](const SummaryRow& s) { return s.stop_stance_share; }, 100.0, " %");
  o += "\n" + peak_force_chart(d, labels) + "\n</div>\n";
  o += health_table(d, labels);
  return o + "</section>\n";
}

// at most kMaxComparisonRows of `rows`: the ones of smallest p_holm (then file order), in file order
std::vector<ComparisonRow> shown_comparisons(const std::vector<ComparisonRow>& rows) {
  if (rows.size() <= kMaxComparisonRows) return rows;
  std::vector<std::size_t> idx(rows.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t x, std::size_t y) { return rows[x].p_holm < rows[y].p_holm; });
  idx.resize(kMaxComparisonRows);
  std::sort(idx.begin(), idx.end());
  std::vector<ComparisonRow> out;
  for (std::size_t i : idx) out.push_back(rows[i]);
  return out;
}

std::string comparison_rows(const std::vector<ComparisonRow>& all_rows) {
  const std::vector<ComparisonRow> rows = shown_comparisons(all_rows);
  std::string o;
  if (rows.size() < all_rows.size())
    o += "<p class=\"how\">" +
         html_escape("The " + std::to_string(rows.size()) + " rows of smallest p Holm of " +
                     std::to_string(all_rows.size()) + "; comparisons.csv has them all.") +
         "</p>\n";
  o += "<div class=\"table-wrap\"><table class=\"cmp\">\n<thead><tr><th>a</th><th>b</th><th>terrain class</th>"
                  "<th>pairs</th><th>a fell</th><th>b fell</th><th>only a fell</th><th>only b fell</th>"
                  "<th>p exact</th><th>p Holm</th><th>verdict</th></tr></thead>\n<tbody>\n";
  for (const ComparisonRow& r : rows) {
    std::string foot_a = r.a.substr(0, r.a.find('/')), foot_b = r.b.substr(0, r.b.find('/'));
    std::string verdict_cell;
    auto better = [&](const std::string& label, const std::string& foot) {
      return "<td class=\"verdict better\" style=\"background:" + foot_tint(foot) + ";border-left:6px solid " +
             foot_colour(foot) + "\">" + html_escape(label) + " falls less</td>";
    };
    if (r.verdict == "a_better")
      verdict_cell = better(r.a, foot_a);
    else if (r.verdict == "b_better")
      verdict_cell = better(r.b, foot_b);
    else
      verdict_cell = "<td class=\"verdict same\">" +
                     html_escape(r.verdict == "no_difference" ? "no difference" : r.verdict) + "</td>";
    o += "<tr><td>" + html_escape(r.a) + "</td><td>" + html_escape(r.b) + "</td><td>" + html_escape(r.terrain_class) +
         "</td><td>" + std::to_string(r.pairs) + "</td><td>" + std::to_string(r.a_only_falls + r.both_fall) +
         "</td><td>" + std::to_string(r.b_only_falls + r.both_fall) + "</td><td>" + std::to_string(r.a_only_falls) +
         "</td><td>" + std::to_string(r.b_only_falls) + "</td><td>" + fmt_sig(r.p_exact, 3) + "</td><td>" +
         fmt_sig(r.p_holm, 3) + "</td>" + verdict_cell + "</tr>\n";
  }
  return o + "</tbody></table></div>\n";
}

std::string comparisons_html(const ReportData& d) {
  std::string o = section_open("comparisons", "Paired comparisons",
                               "Each pair of foot/variant ran on the same terrains. Terrains where only one of the "
                               "two fell decide McNemar's exact test; p is Holm-adjusted across the pairs of a "
                               "class. A coloured verdict names the design that fell less, in its colour.");
  if (d.comparisons.empty())
    return o + empty_note("Only one foot/variant in this batch: nothing to compare.") + "</section>\n";
  std::set<std::pair<std::string, std::string>> all_labels;
  for (const RunRow& r : d.runs) all_labels.insert({r.foot, r.variant});
  if (all_labels.size() > static_cast<std::size_t>(kAllPairsMaxLabels))
    o += "<p class=\"how\">" +
         html_escape("With " + std::to_string(all_labels.size()) + " foot/variant labels (more than " +
                     std::to_string(kAllPairsMaxLabels) + "), each variant is compared with the first variant "
                     "on the same foot, and the feet with each other within each variant.") +
         "</p>\n";
  std::vector<ComparisonRow> all, per_class;
  for (const ComparisonRow& r : d.comparisons) (r.terrain_class == "all" ? all : per_class).push_back(r);
  std::stable_sort(per_class.begin(), per_class.end(), [](const ComparisonRow& a, const ComparisonRow& b) {
    return a.terrain_class < b.terrain_class;
  });
  int decided = 0;
  for (const ComparisonRow& r : per_class) decided += r.verdict == "a_better" || r.verdict == "b_better";
  if (!all.empty()) o += comparison_rows(all);
  if (!per_class.empty())
    o += "<details><summary>per terrain class (" + std::to_string(per_class.size()) + " rows, " +
         std::to_string(decided) + " with a verdict)</summary>\n" + comparison_rows(per_class) + "</details>\n";
  return o + "</section>\n";
}

}  // namespace

// --- the page -----------------------------------------------------------------------------------

// a report of an unfinished batch (hopbench report on a running or stopped batch; src/batch/report_command.cpp)
std::string partial_banner_html(const ReportData& d) {
  if (d.partial.total <= 0) return "";
  return "<p class=\"partial\" style=\"border:2px solid #b00000;background:#fff3f0;padding:0.5em;font-weight:bold\">"
         "Partial report: " + std::to_string(d.partial.done) + " of " + std::to_string(d.partial.total) +
         " runs done (the batch " + html_escape(d.partial.state.empty() ? "is unfinished" : "was " + d.partial.state) +
         " when this page was written). Every figure covers the finished runs only.</p>\n";
}

std::string report_html(const ReportData& d) {
  using namespace report_page;
  std::vector<Label> labels = labels_of(d.runs);
  std::string o;
  o += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       "<title>hopbench report</title>\n<style>";
  o += report_css();
  o += "</style>\n</head>\n<body>\n<main>\n";
  o += partial_banner_html(d);
  o += header_html(d);
  o += terrain_sources_html(d);  // which file each terrain came from
  o += fall_rate_html(d, labels);
  o += boundaries_html(d);
  o += slips_html(d, labels);
  o += model_health_html(d, labels);
  o += cone_health_html(d, kMaxChartVariants);  // the friction cone at the ground
  o += comparisons_html(d);
  o += return_maps_html(d);
  o += backward_hops_html(d, labels);  // strides that land behind the last touchdown
  o += fall_sites_html(d);
  o += strobe_html(d);
  o += "<footer>Written by hopbench from the files of this directory (runs.csv, strides.csv, summary.csv, "
       "comparisons.csv, terrains/); hover a mark for its numbers.</footer>\n";
  o += "</main>\n</body>\n</html>\n";
  return o;
}

}  // namespace hop
