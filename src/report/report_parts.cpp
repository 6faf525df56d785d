// report_parts.cpp: the pieces every section of report.html uses (report/report_parts.h).
#include "report/report_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "eval/csv.h"

namespace hop::report_page {

std::string label_of(const RunRow& r) { return run_label(r.foot, r.variant); }

std::vector<std::string> variants_of(const std::vector<RunRow>& runs) {
  std::vector<std::string> v;
  for (const RunRow& r : runs)
    if (std::find(v.begin(), v.end(), r.variant) == v.end()) v.push_back(r.variant);
  return v;
}

std::vector<Label> labels_of(const std::vector<RunRow>& runs) {
  std::vector<std::string> variants = variants_of(runs);
  if (variants.size() > kMaxChartVariants) variants.resize(kMaxChartVariants);
  std::set<std::string> feet;
  for (const RunRow& r : runs) feet.insert(r.foot);
  std::set<std::pair<std::string, std::string>> present;
  for (const RunRow& r : runs) present.insert({r.foot, r.variant});
  std::vector<Label> out;
  for (const std::string& f : feet)
    for (std::size_t i = 0; i < variants.size(); ++i)
      if (present.count({f, variants[i]})) out.push_back(Label{f, variants[i], static_cast<int>(i)});
  return out;
}

std::vector<LegendItem> label_legend(const std::vector<Label>& labels) {
  std::vector<LegendItem> items;
  for (const Label& l : labels) {
    LegendItem it;
    it.label = l.text();
    it.kind = LegendItem::Kind::swatch;
    it.bar = l.style();
    items.push_back(it);
  }
  return items;
}

const SummaryRow* find_summary(const std::vector<SummaryRow>& rows, const std::string& foot,
                               const std::string& variant, const std::string& cls) {
  for (const SummaryRow& s : rows)
    if (s.foot == foot && s.variant == variant && s.terrain_class == cls) return &s;
  return nullptr;
}

std::string pct(double v, int decimals) { return std::isfinite(v) ? fmt_fixed(100 * v, decimals) + " %" : "\xE2\x80\x93"; }

std::string terrain_name(int i) {
  char b[32];
  std::snprintf(b, sizeof b, "T%04d", i);
  return b;
}

std::string terrain_label(const ReportData& d, int terrain, const std::string& terrain_class) {
  auto it = d.terrain_sources.find(terrain);
  return terrain_name(terrain) + " " + terrain_class + (it == d.terrain_sources.end() ? "" : " " + it->second);
}

Marker cause_marker(const std::string& cause) {
  if (cause == "tilt") return Marker::circle;
  if (cause == "body_contact") return Marker::square;
  if (cause == "collapse") return Marker::triangle;
  if (cause == "stall") return Marker::diamond;
  return Marker::cross;
}

std::string section_open(const std::string& id, const std::string& title, const std::string& how) {
  return "<section id=\"" + id + "\">\n<h2>" + html_escape(title) + "</h2>\n<p class=\"how\">" +
         html_escape(how) + "</p>\n";
}

std::string empty_note(const std::string& s) { return "<p class=\"empty\">" + html_escape(s) + "</p>\n"; }

std::string inline_svg(std::string svg) {
  std::size_t p = svg.find("<svg");
  if (p == std::string::npos) return "";
  svg.erase(0, p);
  for (const char* ns : {" xmlns=\"http://www.w3.org/2000/svg\"", " xmlns:xlink=\"http://www.w3.org/1999/xlink\""}) {
    std::size_t q = svg.find(ns);
    if (q != std::string::npos) svg.erase(q, std::char_traits<char>::length(ns));
  }
  return svg;
}

}  // namespace hop::report_page
