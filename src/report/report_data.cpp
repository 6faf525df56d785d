// report_data.cpp: reading a batch directory for the page, and choosing its sample runs.
#include "report/report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "eval/csv.h"
#include "eval/psi.h"
#include "eval/summary.h"
#include "report/svg_chart.h"
#include "terrain/terrain_io.h"
#include "util/units.h"

namespace hop {

namespace {


bool exists(const std::string& path) { return std::ifstream(path).good(); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// rows of summary.csv / comparisons.csv through the evaluator's row parsers; false on any error
template <class Row, class Parse>
bool read_rows(const std::string& path, const std::string& header, Parse parse, std::vector<Row>& out,
               std::string& error) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line + "\n" != header) {
    error = path + ": unexpected header";
    return false;
  }
  int n = 1;
  try {
    while (std::getline(in, line)) {
      ++n;
      if (line.empty()) continue;
      out.push_back(parse(line, path + ":" + std::to_string(n)));
    }
  } catch (const std::exception& e) {
    error = e.what();
    out.clear();
    return false;
  }
  return true;
}

// a published statistics file of the batch (FILE in dir) when present and readable, else the rows
// computed from runs.csv the same way, with a warning naming what was wrong with the file
template <class Row, class Parse, class Recompute>
std::vector<Row> published_or_recomputed(const std::string& dir, const std::string& file, const std::string& header,
                                         Parse parse, Recompute recompute, std::vector<std::string>& warnings) {
  std::vector<Row> rows;
  std::string err;
  const std::string path = dir + "/" + file;
  if (exists(path) && read_rows<Row>(path, header, parse, rows, err)) return rows;
  if (!err.empty()) warnings.push_back(err + " (recomputed from runs.csv)");
  return recompute();
}

// a manifest value as shown on the page
std::string json_value(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number_float()) {
    double d = v.get<double>();
    return std::fabs(d) >= 1000 ? fmt_fixed(d, 0) : fmt_sig(d, 4);
  }
  if (v.is_null()) return "\xE2\x80\x93";
  return v.dump();
}

void read_manifest(const std::string& dir, ReportData& d) {
  const std::string path = dir + "/manifest.json";
  if (!exists(path)) {
    d.warnings.push_back("manifest.json: missing");
    return;
  }
  nlohmann::json m = nlohmann::json::parse(slurp(path), nullptr, false);
  if (m.is_discarded() || !m.is_object()) {
    d.warnings.push_back("manifest.json: not valid JSON");
    return;
  }
  // (manifest key, label) in display order
  static const std::pair<const char*, const char*> kKeys[] = {
      {"version", "version"},
      {"git_commit", "commit"},
      {"seed", "seed"},
      {"runs_total", "runs"},
      {"runs_done", "runs done"},
      {"shard", "shard"},
      {"threads", "threads"},
      {"wall_seconds", "wall time (s)"},
      {"cpu_seconds", "CPU time (s)"},
      {"simulated_seconds", "simulated (s)"},
      {"physics_steps", "physics steps"},
      {"steps_per_second", "steps per second"},
      {"runs_peak_rss_mb", "peak memory of the runs (MB)"},
      {"start_time", "started"},
      {"end_time", "finished"},
      {"complete", "complete"},
      {"config_hash", "config hash"},
      {"terrain_set_hash", "terrain-set hash"},
  };
  for (const auto& [key, label] : kKeys)
    if (m.contains(key)) d.facts.emplace_back(label, json_value(m[key]));
}

// terrains.csv `source` cells by terrain; the columns are found by name, so a
// terrains.csv written before the column (schema 2) simply has no sources
void read_terrain_sources(const std::string& dir, ReportData& d) {
  const std::string path = dir + "/terrains.csv";
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line)) return;
  auto cells = [](const std::string& l) {
    std::vector<std::string> c;
    std::stringstream ss(l);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (!l.empty() && l.back() == ',') c.emplace_back();
    return c;
  };
  const std::vector<std::string> head = cells(line);
  const auto at = [&head](const char* name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const std::size_t ti = at("terrain"), si = at("source");
  if (ti >= head.size() || si >= head.size()) return;
  for (int n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> c = cells(line);
    if (c.size() != head.size()) {
      d.warnings.push_back(path + ":" + std::to_string(n) + ": expected " + std::to_string(head.size()) +
                           " columns (terrain sources not shown)");
      d.terrain_sources.clear();
      return;
    }
    if (c[si].empty()) continue;
    d.terrain_sources[std::atoi(c[ti].c_str())] = c[si];
  }
}

}  // namespace

std::string chaos_coverage_warning(const std::vector<RunRow>& runs) {
  int simulated = 0, short_runs = 0;
  for (const RunRow& r : runs) {
    if (is_sim_error(r)) continue;
    ++simulated;
    if (r.chaos_note == "too_few_strides") ++short_runs;
  }
  if (simulated == 0 || 2 * short_runs <= simulated) return "";
  return "stride chaos: " + std::to_string(short_runs) + " of " + std::to_string(simulated) +
         " runs have too few strides for the chaos metrics (runs.csv chaos_note; eval.lyapunov_min_n, "
         "batch.duration_s, docs/evaluation.md)";
}

// --- reading ------------------------------------------------------------------------------------

namespace {

// the fall sites of d.runs on the terrain profiles of the falls (a profile unreadable: a warning)
void read_fall_sites(const std::string& dir, ReportData& d) {
  std::map<int, Terrain> terrains;
  std::set<int> unreadable;
  for (const RunRow& r : d.runs) {
    if (!is_fall(r) || !std::isfinite(r.fall_x_m) || unreadable.count(r.terrain)) continue;
    auto it = terrains.find(r.terrain);
    if (it == terrains.end()) {
      const std::string path = dir + "/terrains/" + terrain_file_name(r.terrain);
      try {
        it = terrains.emplace(r.terrain, read_terrain_file(path, r.terrain)).first;
      } catch (const std::exception& e) {
        unreadable.insert(r.terrain);
        d.warnings.push_back(std::string("fall sites: ") + e.what());
        continue;
      }
    }
    const Terrain& t = it->second;
    if (t.segments.empty()) continue;
    FallSite f;
    f.terrain = r.terrain;
    f.terrain_class = r.terrain_class;
    f.foot = r.foot;
    f.variant = r.variant;
    f.cause = to_string(r.fall_cause);
    f.x_m = r.fall_x_m;
    f.slope_deg = deg_from_rad(ground_slope_at(t, r.fall_x_m));
    f.mu_s = t.segments[static_cast<std::size_t>(segment_index_at(t, r.fall_x_m))].material.mu_s;
    d.fall_sites.push_back(f);
  }
}

}  // namespace

ReportData read_report_data(const std::string& dir) {
  ReportData d;
  read_manifest(dir, d);
  const std::string cfg_path = dir + "/config.toml";
  double& alpha = d.alpha;
  alpha = EvalParams{}.alpha;
  bool posterior = posterior_boundaries(BatchParams{});
  if (exists(cfg_path)) {
    d.config_toml = slurp(cfg_path);
    try {
      const Config cfg = load_config(cfg_path);
      alpha = cfg.eval.alpha, posterior = posterior_boundaries(cfg.batch);
    } catch (const std::exception& e) {
      d.warnings.push_back(std::string("config.toml: ") + e.what());
    }
  }
  d.runs = read_runs_csv(dir + "/runs.csv");  // required: throws CsvError
  read_terrain_sources(dir, d);
  if (std::string w = chaos_coverage_warning(d.runs); !w.empty()) d.warnings.push_back(w);
  if (exists(dir + "/strides.csv")) {
    try {
      d.strides = read_strides_csv(dir + "/strides.csv");
    } catch (const std::exception& e) {
      d.warnings.push_back(e.what());
    }
  }
  // published statistics when present, else computed from runs.csv the same way
  const std::vector<RunRow>& runs = d.runs;
  d.summary = published_or_recomputed<SummaryRow>(
      dir, "summary.csv", summary_csv_header(), parse_summary_row, [&] { return summarize(runs); }, d.warnings);
  d.comparisons = published_or_recomputed<ComparisonRow>(
      dir, "comparisons.csv", comparisons_csv_header(), parse_comparison_row,
      [&] { return compare_pairs(runs, alpha); }, d.warnings);
  d.boundaries = published_or_recomputed<BoundaryRow>(
      dir, "boundaries.csv", boundaries_csv_header(), parse_boundary_row,
      [&] { return fitted_boundaries(runs, posterior); }, d.warnings);
  d.d50_comparisons = published_or_recomputed<D50ComparisonRow>(
      dir, "boundary_comparisons.csv", boundary_comparisons_csv_header(), parse_d50_comparison_row,
      [&] { return fitted_d50_comparisons(runs, posterior); }, d.warnings);
  read_fall_sites(dir, d);
  return d;
}

// --- choosing sample runs -----------------------------------------------------------------------

std::vector<RunRow> pick_strobe_runs(const std::vector<RunRow>& runs, int n) {
  std::vector<RunRow> out;
  if (n <= 0) return out;
  // tiers: falls, sim errors, the rest; within a tier, round robin over the feet
  auto tier = [](const RunRow& r) { return is_fall(r) ? 0 : is_sim_error(r) ? 1 : 2; };
  for (int t = 0; t < 3 && static_cast<int>(out.size()) < n; ++t) {
    std::map<std::string, std::vector<const RunRow*>> by_foot;
    for (const RunRow& r : runs)
      if (tier(r) == t) by_foot[r.foot].push_back(&r);
    for (std::size_t k = 0; static_cast<int>(out.size()) < n; ++k) {
      bool any = false;
      for (auto& [foot, list] : by_foot) {
        if (k >= list.size()) continue;
        any = true;
        if (static_cast<int>(out.size()) < n) out.push_back(*list[k]);
      }
      if (!any) break;
    }
  }
  return out;
}

std::vector<ReturnMapPick> pick_return_map_runs(const std::vector<RunRow>& runs,
                                                const std::vector<StrideRow>& strides) {
  std::map<std::tuple<int, std::string, std::string>, int> count;
  for (const StrideRow& s : strides) ++count[{s.terrain, s.foot, s.variant}];
  std::map<std::string, std::vector<const RunRow*>> by_foot;
  for (const RunRow& r : runs)
    if (count[{r.terrain, r.foot, r.variant}] >= 3) by_foot[r.foot].push_back(&r);
  auto cv = [](const RunRow* r) { return std::isfinite(r->stride_cv) ? r->stride_cv : 1e300; };
  std::vector<ReturnMapPick> out;
  for (auto& [foot, list] : by_foot) {
    // most regular: periodic with the smallest CV, else the smallest CV
    const RunRow* regular = nullptr;
    for (const RunRow* r : list)
      if (r->stride_period > 0 && (!regular || cv(r) < cv(regular))) regular = r;
    std::string regular_kind = "periodic";
    if (!regular) {
      regular_kind = "most regular";
      for (const RunRow* r : list)
        if (!regular || cv(r) < cv(regular)) regular = r;
    }
    // least regular: chaotic with the largest exponent, else aperiodic or any with the largest CV
    const RunRow* wild = nullptr;
    std::string wild_kind = "chaotic";
    for (const RunRow* r : list)
      if (r != regular && r->chaotic == 1 &&
          (!wild || std::isfinite(r->stride_lyapunov) > std::isfinite(wild->stride_lyapunov) ||
           r->stride_lyapunov > wild->stride_lyapunov))
        wild = r;
    auto larger_cv = [&](const RunRow* r, const RunRow* w) {
      double a = std::isfinite(r->stride_cv) ? r->stride_cv : -1, b = std::isfinite(w->stride_cv) ? w->stride_cv : -1;
      return a > b;
    };
    if (!wild) {
      wild_kind = "aperiodic";
      for (const RunRow* r : list)
        if (r != regular && r->stride_period == 0 && (!wild || larger_cv(r, wild))) wild = r;
    }
    if (!wild) {
      wild_kind = "least regular";
      for (const RunRow* r : list)
        if (r != regular && (!wild || larger_cv(r, wild))) wild = r;
    }
    if (regular) out.push_back(ReturnMapPick{*regular, regular_kind});
    if (wild) out.push_back(ReturnMapPick{*wild, wild_kind});
  }
  return out;
}

}  // namespace hop
