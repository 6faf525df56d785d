// report_parts.h: what the sections of report.html share — the (foot, variant) labels charted, the
// bounds of the page, number and terrain formatting, section frames — and the sections drawn in
// report_runs.cpp (runs one by one: return maps, backward hops, fall sites, strobe pictures, terrain
// sources). Internal to the report layer; report_html.h is its interface.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "eval/summary.h"
#include "report/report_html.h"
#include "report/svg_chart.h"

namespace hop::report_page {

// bounds of the page, whatever the batch (docs/report.md): a batch of 1000 variants wrote 173 MB
constexpr std::size_t kMaxChartVariants = 12;  ///< variants in the per-variant charts and tables

/// A (foot, variant) label of a batch: feet sorted, variants in order of first appearance.
struct Label {
  std::string foot, variant;
  int variant_index = 0;
  std::string text() const { return run_label(foot, variant); }
  BarStyle style() const { return BarStyle{foot, variant_index}; }
};

std::string label_of(const RunRow& r);
/// The variants of the runs in order of first appearance.
std::vector<std::string> variants_of(const std::vector<RunRow>& runs);
/// The labels charted: every foot with the first kMaxChartVariants variants (config order).
std::vector<Label> labels_of(const std::vector<RunRow>& runs);
std::vector<LegendItem> label_legend(const std::vector<Label>& labels);
const SummaryRow* find_summary(const std::vector<SummaryRow>& rows, const std::string& foot,
                               const std::string& variant, const std::string& cls);
/// "12.5 %", or a dash for a missing value.
std::string pct(double v, int decimals = 1);
/// "T0003"
std::string terrain_name(int i);
/// "T0003 hills", or "T0003 file my-hill.csv" for a terrain read from a file (terrains.csv source).
std::string terrain_label(const ReportData& d, int terrain, const std::string& terrain_class);
/// The fall-site marker of a fall cause.
Marker cause_marker(const std::string& cause);
/// A section's opening: its anchor, title and the line that says how to read it.
std::string section_open(const std::string& id, const std::string& title, const std::string& how);
std::string empty_note(const std::string& s);
/// An <svg> document as an inline element: no XML prolog, no namespace URL (inline SVG needs none).
std::string inline_svg(std::string svg);

// --- sections of runs one by one (report_runs.cpp) -------------------------------------------------
/// The terrains read with --terrain-file and their files (terrains.csv source); "" when none.
std::string terrain_sources_html(const ReportData& d);
/// Stride return maps: per foot, the most regular run beside the least regular.
std::string return_maps_html(const ReportData& d);
/// Backward hops per label: strides whose next touchdown lands behind this one.
std::string backward_hops_html(const ReportData& d, const std::vector<Label>& labels);
/// Where falls happen: along the terrain, and slope against friction.
std::string fall_sites_html(const ReportData& d);
/// Strobe pictures of sample runs.
std::string strobe_html(const ReportData& d);

}  // namespace hop::report_page
