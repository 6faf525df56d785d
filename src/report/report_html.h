// report_html.h: DIR/report.html — one self-contained page of plots over a batch directory
// (docs/report.md): fall rates with Wilson intervals, stance slips, touchdown skids and
// torque-limited stances, model health (stances at the end of leg travel, peak ground force in body
// weights), the paired comparisons, stride return maps, where falls happen, and strobe
// pictures.
//
// Reading and drawing are pure functions over the batch's files and eval/; the report never
// simulates: the strobe pictures of sample runs are drawn by the batch layer (src/batch/strobes.cpp)
// and handed over as data. docs/report.md describes the page.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "eval/boundary.h"
#include "eval/rows.h"

namespace hop {

/// What the page shows beyond the CSVs.
struct ReportOptions {
  int strobe_runs = 6;            ///< sample runs re-simulated for strobe pictures, [0, 100]
  double strobe_window_s = 4.0;   ///< s of each strobe picture: before the fall, or from the start, (0, 3600]
};

/// One strobe picture of a sample run, ready for the page.
struct StrobePicture {
  std::string caption;  ///< terrain, foot, variant, outcome (plain text; escaped by the page)
  std::string svg;      ///< an <svg> element (trusted markup from strobe_svg), or empty
  std::string note;     ///< why there is no picture, or what is special about it (plain text)
  std::string foot;     ///< for the caption colour
};

/// Where one fall happened: the terrain under the hip at the fall.
struct FallSite {
  int terrain = 0;
  std::string terrain_class, foot, variant, cause;
  double x_m = 0;        ///< hip x at the fall, m
  double slope_deg = 0;  ///< ground slope at x, deg (positive uphill towards +x)
  double mu_s = 0;       ///< static friction of the segment under x
};

/// Everything the page shows, read from a batch directory.
struct ReportData {
  std::vector<std::pair<std::string, std::string>> facts;  ///< manifest.json, key -> shown value
  std::string config_toml;                   ///< DIR/config.toml as written (empty when absent)
  std::vector<RunRow> runs;
  std::vector<StrideRow> strides;
  double alpha = 0.05;                       ///< eval.alpha of config.toml (the comparisons' level)
  std::vector<SummaryRow> summary;           ///< summary.csv, or computed from runs
  std::vector<ComparisonRow> comparisons;    ///< comparisons.csv, or computed from runs
  std::vector<BoundaryRow> boundaries;       ///< boundaries.csv, or computed from runs
  std::vector<D50ComparisonRow> d50_comparisons;  ///< boundary_comparisons.csv, or computed from runs
  std::vector<FallSite> fall_sites;          ///< falls whose terrain profile could be read
  std::vector<std::string> warnings;         ///< files that could not be read (shown on the page)
  std::vector<StrobePicture> strobes;
  /// terrains.csv `source`: terrain -> the name of the file it was read from
  /// (`--terrain-file`); generated terrains are not in it.
  std::map<int, std::string> terrain_sources;
  /// Set by `hopbench report` for an unfinished batch (running, or stopped before its end): the
  /// runs done so far of how many; total 0 = a finished batch. The page says so at its top.
  struct Partial {
    long long done = 0, total = 0;
    std::string state;  ///< "running" or "stopped"
  } partial;
};

/// The banner of a partial report ("" for a finished batch).
std::string partial_banner_html(const ReportData& d);

/// Reads DIR: manifest.json, config.toml, runs.csv (required), strides.csv, summary.csv,
/// comparisons.csv (each computed from runs.csv when absent) and terrains/T*.csv of the falls.
ReportData read_report_data(const std::string& dir);

/// The page's warning when most simulated runs are too short for the stride-chaos metrics, else "".
std::string chaos_coverage_warning(const std::vector<RunRow>& runs);

/// The failure-boundary section: fall rate against difficulty per class, fits, d50 bands, table.
std::string boundaries_html(const ReportData& d);

/// The page's style sheet (inlined into it).
const char* report_css();

/// The page as a string: deterministic, self-contained (inline SVG and CSS, no script, no network).
std::string report_html(const ReportData& d);

/// The sample runs for strobe pictures, at most n: falls (fell, stalled), then sim errors, then the
/// others; within each, one foot after another (round robin) in runs.csv order.
std::vector<RunRow> pick_strobe_runs(const std::vector<RunRow>& runs, int n);

/// Runs chosen for return maps: per foot, the most regular periodic run and the most chaotic one
/// (chaotic flag, else aperiodic with the largest CV), each with at least 3 strides.
struct ReturnMapPick {
  RunRow run;
  std::string kind;  ///< "periodic", "chaotic", "aperiodic", "irregular"
};
std::vector<ReturnMapPick> pick_return_map_runs(const std::vector<RunRow>& runs,
                                                const std::vector<StrideRow>& strides);


}  // namespace hop
