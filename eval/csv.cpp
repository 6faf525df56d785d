// csv.cpp: column tables of runs, strides, events, summary, comparisons and compare's regression
// verdicts; cell formatting and strict parsing (the boundary tables: csv_boundary.cpp).
#include "csv.h"

#include <sys/stat.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <tuple>

#include "csv_columns.h"
#include "regression.h"

namespace hop {

namespace {

// an error of writing a cell of `column`
[[noreturn]] void format_error(const char* column, const std::string& what) {
  throw CsvError(std::string("format: column ") + column + ": " + what);
}

// a whole cell as a T; an empty optional cell gives `missing`, and a value that `allowed` rejects
// is an error like a malformed one (`expected` names the kind of cell wanted)
template <class T, class Allowed>
T parse_number_cell(const std::string& cell, bool optional, T missing, Allowed allowed, const char* expected,
                    const std::string& where, const char* column) {
  if (cell.empty()) {
    if (optional) return missing;
    throw CsvError(where + ": column " + column + ": empty");
  }
  T v = 0;
  auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (res.ec != std::errc() || res.ptr != cell.data() + cell.size() || !allowed(v))
    throw CsvError(where + ": column " + column + ": " + expected + ": '" + cell + "'");
  return v;
}

}  // namespace

namespace csv_detail {

void append_real(std::string& out, double v, int precision, bool optional, const char* column) {
  if (!std::isfinite(v)) {
    if (optional) return;  // empty cell
    format_error(column, "value is not finite");
  }
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, precision);
  if (res.ec != std::errc()) format_error(column, "value out of range");
  std::string s(buf, res.ptr);
  // "-0.000" -> "0.000": a sign on a rounded zero is noise
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  out += s;
}

void append_int(std::string& out, int v, bool optional) {
  if (optional && v < 0) return;
  char buf[16];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

void append_str(std::string& out, const std::string& v, const char* column) {
  if (v.find_first_of(",\"\r\n") != std::string::npos)
    format_error(column, "'" + v + "' contains a comma, quote or line break");
  out += v;
}

int parse_int_cell(const std::string& cell, bool optional, const std::string& where, const char* column) {
  // an optional integer column (stride_period, chaotic) writes -1 as an empty cell: never negative
  auto allowed = [optional](int v) { return !(optional && v < 0); };
  return parse_number_cell(cell, optional, -1, allowed, "not an integer", where, column);
}

double parse_real_cell(const std::string& cell, bool optional, const std::string& where, const char* column) {
  auto allowed = [](double v) { return std::isfinite(v); };
  return parse_number_cell(cell, optional, std::numeric_limits<double>::quiet_NaN(), allowed, "not a number", where,
                           column);
}

void check_cell_range(double v, double lo, double hi, const std::string& cell, const std::string& where,
                      const char* column) {
  if (v >= lo && v <= hi) return;
  auto g = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", x);
    return std::string(b);
  };
  std::string range = lo > -kCellMagnitudeMax && hi < kCellMagnitudeMax ? "[" + g(lo) + ", " + g(hi) + "]"
                      : lo > -kCellMagnitudeMax                         ? "(at least " + g(lo) + ")"
                      : hi < kCellMagnitudeMax                          ? "(at most " + g(hi) + ")"
                                                                        : "(magnitude at most " + g(hi) + ")";
  throw CsvError(where + ": column " + column + ": " + cell + " is out of range " + range);
}

namespace {

[[noreturn]] void row_error(const std::string& where, const char* column, const std::string& what) {
  throw CsvError(where + ": column " + column + ": " + what);
}

std::string cell4(double v) {
  std::string s;
  append_real(s, v, 4, true, "value");
  return s;
}

}  // namespace

void check_row(const RunRow& r, const std::string& where) {
  // the fall cause that goes with each outcome
  const char* cause = to_string(r.fall_cause);
  const bool cause_fits = r.outcome == Outcome::completed ? r.fall_cause == FallCause::none
                          : r.outcome == Outcome::stalled ? r.fall_cause == FallCause::stall
                          : r.outcome == Outcome::sim_error
                              ? r.fall_cause == FallCause::sim_error
                              : r.fall_cause == FallCause::body_contact || r.fall_cause == FallCause::tilt ||
                                    r.fall_cause == FallCause::collapse;
  if (!cause_fits)
    row_error(where, "fall_cause", "'" + std::string(cause) + "' does not go with outcome '" + to_string(r.outcome) +
                                       "'");
  if (r.outcome == Outcome::completed) {
    if (!std::isnan(r.fall_time_s)) row_error(where, "fall_time_s", cell4(r.fall_time_s) + " for a completed run (expected empty)");
    if (!std::isnan(r.fall_x_m)) row_error(where, "fall_x_m", cell4(r.fall_x_m) + " for a completed run (expected empty)");
  } else {
    if (std::isnan(r.fall_time_s))
      row_error(where, "fall_time_s", std::string("empty for outcome '") + to_string(r.outcome) + "'");
    if (r.fall_time_s > r.sim_time_s)
      row_error(where, "fall_time_s", cell4(r.fall_time_s) + " is after the end of the run (sim_time_s " +
                                          cell4(r.sim_time_s) + ")");
  }
  if (r.slip_events == 0 && r.slip_distance_m != 0)
    row_error(where, "slip_distance_m", "slip distance without slip_events");
  if (r.backward_hops > r.hops) row_error(where, "backward_hops", "more backward hops than hops");
}

void check_row(const EventRow& r, const std::string& where) {
  const std::string want = event_value_unit(r.type);
  if (r.unit != want)
    row_error(where, "unit", "'" + r.unit + "' does not go with type '" + r.type + "' (expected '" + want + "')");
}

void check_row(const ComparisonRow& r, const std::string& where) {
  if (r.a_foot + "/" + r.a_variant != r.a)
    row_error(where, "a_foot", "'" + r.a_foot + "' and a_variant '" + r.a_variant + "' do not make a '" + r.a + "'");
  if (r.b_foot + "/" + r.b_variant != r.b)
    row_error(where, "b_foot", "'" + r.b_foot + "' and b_variant '" + r.b_variant + "' do not make b '" + r.b + "'");
}

void complete_row(EventRow& r) {
  if (r.unit.empty()) r.unit = event_value_unit(r.type);
}

}  // namespace csv_detail

std::string csv_safe_text(const std::string& text) {
  std::string out = text;
  for (char& ch : out) {
    if (ch == ',') ch = ';';
    else if (ch == '"') ch = '\'';
    else if (static_cast<unsigned char>(ch) < 0x20) ch = ' ';
  }
  return out;
}

namespace csv_detail {

std::vector<std::string> split_line(const std::string& line) {
  std::string l = line;
  if (!l.empty() && l.back() == '\n') l.pop_back();
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = l.find(',', start);
    if (comma == std::string::npos) {
      cells.push_back(l.substr(start));
      break;
    }
    cells.push_back(l.substr(start, comma - start));
    start = comma + 1;
  }
  return cells;
}

}  // namespace csv_detail

using namespace csv_detail;

namespace {

const std::vector<std::string> kEventTypes = {"slip", "skid", "arm_touch", "torque_limit", "fall", "sim_error"};
const std::vector<std::string> kChaosNotes = {"", "sim_error", "too_few_strides", "chaos_undefined", "short_for_sampen",
                                              "sampen_undefined"};
const std::vector<std::string> kVerdicts = {"a_better", "b_better", "no_difference"};
const std::vector<std::string> kEventUnits = {"m", "s", "cause_code"};

// the older layouts the readers still accept (docs/schema.md): runs.csv of schema 3 (before
// backward_hops), 4 (before chaos_p) and 5 (before the cone columns), events.csv of schema 2 (before unit)
const std::vector<Layout> kRunLayouts = {{3, 28}, {4, 29}, {5, 30}};
const std::vector<Layout> kEventLayouts = {{2, 9}};

// What a batch can write, so what a reader accepts (docs/evaluation.md, "What the readers refuse")
constexpr double kMaxTimeS = 3601;    // batch.duration_s is at most 3600 s (the last step may pass it)
constexpr double kMaxLengthM = 1e7;   // terrain coordinates lie within +-1e6 m
constexpr double kMaxIndex = 1e7;     // terrain, stride and segment indices
constexpr double kMaxCount = std::numeric_limits<int>::max();
constexpr double kMaxValue = kCellMagnitudeMax;

const std::vector<Column<RunRow>>& run_cols() {
  using R = RunRow;
  static const std::vector<Column<R>> c = {
      in_range(int_col<R>("terrain", &R::terrain), 0, kMaxIndex),
      str_col<R>("terrain_class", &R::terrain_class),
      str_col<R>("foot", &R::foot),
      str_col<R>("variant", &R::variant),
      outcome_col<R>("outcome", &R::outcome),
      cause_col<R>("fall_cause", &R::fall_cause),
      in_range(opt_real_col<R>("fall_time_s", 4, &R::fall_time_s), 0, kMaxTimeS),
      in_range(opt_real_col<R>("fall_x_m", 4, &R::fall_x_m), -kMaxLengthM, kMaxLengthM),
      in_range(real_col<R>("sim_time_s", 4, &R::sim_time_s), 0, kMaxTimeS),
      in_range(opt_real_col<R>("distance_m", 4, &R::distance_m), -kMaxLengthM, kMaxLengthM),
      count_col<R>("hops", &R::hops),
      count_col<R>("slip_events", &R::slip_events),
      in_range(real_col<R>("slip_distance_m", 5, &R::slip_distance_m), 0, kMaxLengthM),
      count_col<R>("torque_limited_stances", &R::torque_limited_stances),
      count_col<R>("arm_touches", &R::arm_touches),
      in_range(opt_real_col<R>("max_friction_use", 4, &R::max_friction_use), 0, kMaxValue),
      in_range(opt_real_col<R>("stride_mean_m", 4, &R::stride_mean_m), -kMaxLengthM, kMaxLengthM),
      in_range(opt_real_col<R>("stride_cv", 5, &R::stride_cv), 0, kMaxValue),
      opt_real_col<R>("stride_return_slope", 4, &R::stride_return_slope),
      in_range(opt_int_col<R>("stride_period", &R::stride_period), 0, kMaxIndex),  // at most a quarter of the strides
      opt_real_col<R>("stride_lyapunov", 4, &R::stride_lyapunov),
      in_range(opt_real_col<R>("stride_sampen", 4, &R::stride_sampen), 0, kMaxValue),
      in_range(opt_int_col<R>("chaotic", &R::chaotic), 0, 1),
      // model health and touchdown skids, after the pinned key columns (docs/schema.md)
      count_col<R>("skid_events", &R::skid_events),
      count_col<R>("stop_stances", &R::stop_stances),
      in_range(opt_real_col<R>("peak_force_bw", 3, &R::peak_force_bw), 0, kMaxValue),
      // difficulty and chaos coverage
      in_range(opt_real_col<R>("difficulty", 4, &R::difficulty), 0, 1),
      str_col<R>("chaos_note", &R::chaos_note, kChaosNotes, true),
      // backward hops; empty when unknown (a batch written before this column)
      in_range(opt_int_col<R>("backward_hops", &R::backward_hops), 0, kMaxCount),
      // the chaos test's p-value; empty when periodic or undefined (or a batch written before it)
      in_range(opt_real_col<R>("chaos_p", 4, &R::chaos_p), 0, 1),
      // the friction cone at the ground over the loaded time; empty without it (or a batch written before)
      in_range(opt_real_col<R>("cone_excess_share", 5, &R::cone_excess_share), 0, 1),
      in_range(opt_real_col<R>("cone_infeasible_share", 5, &R::cone_infeasible_share), 0, 1),
      in_range(opt_real_col<R>("loaded_s", 4, &R::loaded_s), 0, kMaxTimeS),
  };
  return c;
}

const std::vector<Column<StrideRow>>& stride_cols() {
  using R = StrideRow;
  static const std::vector<Column<R>> c = {
      in_range(int_col<R>("terrain", &R::terrain), 0, kMaxIndex),
      str_col<R>("foot", &R::foot),
      str_col<R>("variant", &R::variant),
      in_range(int_col<R>("stride", &R::stride), 0, kMaxIndex),
      in_range(real_col<R>("t_touchdown_s", 4, &R::t_touchdown_s), 0, kMaxTimeS),
      in_range(real_col<R>("x_touchdown_m", 4, &R::x_touchdown_m), -kMaxLengthM, kMaxLengthM),
      in_range(real_col<R>("slope_deg", 3, &R::slope_deg), -90, 90),
      in_range(opt_real_col<R>("ground_angle_error_deg", 3, &R::ground_angle_error_deg), -360, 360),
      in_range(real_col<R>("length_m", kStrideLengthPrecision, &R::length_m), -kMaxLengthM, kMaxLengthM),
      in_range(real_col<R>("period_s", 4, &R::period_s), 0, kMaxTimeS),
      in_range(opt_real_col<R>("apex_m", 4, &R::apex_m), -kMaxLengthM, kMaxLengthM),
      in_range(int_col<R>("slipped", &R::slipped), 0, 1),
      in_range(int_col<R>("torque_limited", &R::torque_limited), 0, 1),
      in_range(opt_real_col<R>("friction_use", 4, &R::friction_use), 0, kMaxValue),
  };
  return c;
}

const std::vector<Column<EventRow>>& event_cols() {
  using R = EventRow;
  static const std::vector<Column<R>> c = {
      in_range(int_col<R>("terrain", &R::terrain), 0, kMaxIndex),
      str_col<R>("foot", &R::foot),
      str_col<R>("variant", &R::variant),
      in_range(real_col<R>("t_s", 4, &R::t_s), 0, kMaxTimeS),
      in_range(opt_real_col<R>("x_m", 4, &R::x_m), -kMaxLengthM, kMaxLengthM),
      in_range(int_col<R>("segment", &R::segment), -1, kMaxIndex),
      str_col<R>("type", &R::type, kEventTypes),
      in_range(real_col<R>("value", 5, &R::value), 0, kMaxValue),
      str_col<R>("detail", &R::detail, {}, true),
      str_col<R>("unit", &R::unit, kEventUnits),  // the unit of value
  };
  return c;
}

const std::vector<Column<SummaryRow>>& summary_cols() {
  using R = SummaryRow;
  static const std::vector<Column<R>> c = {
      str_col<R>("foot", &R::foot),
      str_col<R>("variant", &R::variant),
      str_col<R>("terrain_class", &R::terrain_class),
      count_col<R>("runs", &R::runs),
      count_col<R>("falls", &R::falls),
      in_range(opt_real_col<R>("fall_rate", 4, &R::fall_rate), 0, 1),
      in_range(opt_real_col<R>("fall_ci_low", 4, &R::fall_ci_low), 0, 1),
      in_range(opt_real_col<R>("fall_ci_high", 4, &R::fall_ci_high), 0, 1),
      in_range(opt_real_col<R>("slips_per_100_hops", 3, &R::slips_per_100_hops), 0, kMaxValue),
      in_range(opt_real_col<R>("torque_limited_share", 4, &R::torque_limited_share), 0, kMaxValue),
      in_range(opt_real_col<R>("arm_touches_per_100_hops", 3, &R::arm_touches_per_100_hops), 0, kMaxValue),
      in_range(opt_real_col<R>("mean_distance_m", 3, &R::mean_distance_m), -kMaxLengthM, kMaxLengthM),
      in_range(opt_real_col<R>("median_stride_cv", 5, &R::median_stride_cv), 0, kMaxValue),
      in_range(opt_real_col<R>("chaotic_share", 4, &R::chaotic_share), 0, 1),
      count_col<R>("sim_errors", &R::sim_errors),
      int_col<R>("hops", &R::hops),
      in_range(opt_real_col<R>("skids_per_100_hops", 3, &R::skids_per_100_hops), 0, kMaxValue),
      in_range(opt_real_col<R>("stop_stance_share", 4, &R::stop_stance_share), 0, kMaxValue),
      in_range(opt_real_col<R>("peak_force_bw", 3, &R::peak_force_bw), 0, kMaxValue),
      // backward hops
      in_range(opt_int_col<R>("backward_hops", &R::backward_hops), 0, kMaxCount),
      in_range(opt_real_col<R>("backward_hops_per_100_hops", 3, &R::backward_hops_per_100_hops), 0, 100),
      // the friction cone at the ground, pooled over the runs' loaded time
      in_range(opt_real_col<R>("cone_excess_share", 5, &R::cone_excess_share), 0, 1),
      in_range(opt_real_col<R>("cone_infeasible_share", 5, &R::cone_infeasible_share), 0, 1),
  };
  return c;
}

const std::vector<Column<ComparisonRow>>& comparison_cols() {
  using R = ComparisonRow;
  static const std::vector<Column<R>> c = {
      str_col<R>("a", &R::a),
      str_col<R>("b", &R::b),
      str_col<R>("terrain_class", &R::terrain_class),
      count_col<R>("pairs", &R::pairs),
      count_col<R>("a_only_falls", &R::a_only_falls),
      count_col<R>("b_only_falls", &R::b_only_falls),
      count_col<R>("both_fall", &R::both_fall),
      count_col<R>("neither", &R::neither),
      in_range(real_col<R>("p_exact", 6, &R::p_exact), 0, 1),
      in_range(real_col<R>("p_holm", 6, &R::p_holm), 0, 1),
      str_col<R>("verdict", &R::verdict, kVerdicts),
      // the labels' parts, named as in runs.csv
      str_col<R>("a_foot", &R::a_foot),
      str_col<R>("a_variant", &R::a_variant),
      str_col<R>("b_foot", &R::b_foot),
      str_col<R>("b_variant", &R::b_variant),
  };
  return c;
}

const std::vector<Column<RegressionRow>>& regression_cols() {
  using R = RegressionRow;
  static const std::vector<Column<R>> c = {
      str_col<R>("foot", &R::foot),
      str_col<R>("variant", &R::variant),
      str_col<R>("terrain_class", &R::terrain_class),
      count_col<R>("pairs", &R::pairs),
      count_col<R>("base_falls", &R::base_falls),
      count_col<R>("cand_falls", &R::cand_falls),
      in_range(opt_real_col<R>("base_fall_rate", 4, &R::base_fall_rate), 0, 1),
      in_range(opt_real_col<R>("cand_fall_rate", 4, &R::cand_fall_rate), 0, 1),
      count_col<R>("base_only_falls", &R::base_only_falls),
      count_col<R>("cand_only_falls", &R::cand_only_falls),
      in_range(real_col<R>("p_exact", 6, &R::p_exact), 0, 1),
      in_range(real_col<R>("p_holm", 6, &R::p_holm), 0, 1),
      str_col<R>("verdict", &R::verdict, {"regression", "improvement", "no_difference"}),
  };
  return c;
}

}  // namespace

std::string runs_csv_header() { return header(run_cols()); }
std::string format_csv(const RunRow& r) { return format(run_cols(), r); }
std::string strides_csv_header() { return header(stride_cols()); }
std::string format_csv(const StrideRow& r) { return format(stride_cols(), r); }
std::string events_csv_header() { return header(event_cols()); }
std::string format_csv(const EventRow& r) { return format(event_cols(), r); }
std::string summary_csv_header() { return header(summary_cols()); }
std::string format_csv(const SummaryRow& r) { return format(summary_cols(), r); }
std::string comparisons_csv_header() { return header(comparison_cols()); }
std::string format_csv(const ComparisonRow& r) { return format(comparison_cols(), r); }

RunRow parse_run_row(const std::string& line, const std::string& where) { return parse(run_cols(), line, where); }
StrideRow parse_stride_row(const std::string& line, const std::string& where) {
  return parse(stride_cols(), line, where);
}
EventRow parse_event_row(const std::string& line, const std::string& where) { return parse(event_cols(), line, where); }
SummaryRow parse_summary_row(const std::string& line, const std::string& where) {
  return parse(summary_cols(), line, where);
}
ComparisonRow parse_comparison_row(const std::string& line, const std::string& where) {
  return parse(comparison_cols(), line, where);
}

std::string regression_csv_header() { return header(regression_cols()); }
std::string format_csv(const RegressionRow& r) { return format(regression_cols(), r); }
RegressionRow parse_regression_row(const std::string& line, const std::string& where) {
  return parse(regression_cols(), line, where);
}

std::vector<RunRow> read_runs_csv(const std::string& path) { return read_file(run_cols(), kRunLayouts, path); }
std::vector<StrideRow> read_strides_csv(const std::string& path) { return read_file(stride_cols(), {}, path); }
std::vector<EventRow> read_events_csv(const std::string& path) { return read_file(event_cols(), kEventLayouts, path); }

const char* event_value_unit(const std::string& type) {
  if (type == "slip" || type == "skid") return "m";
  if (type == "arm_touch" || type == "torque_limit") return "s";
  if (type == "fall" || type == "sim_error") return "cause_code";
  return "";
}

double csv_rounded(double v, int precision) {
  if (!std::isfinite(v)) return v;
  std::string s;
  append_real(s, v, precision, false, "value");
  return parse_real_cell(s, false, "round", "value");
}

bool run_order(const RunRow& a, const RunRow& b) {
  return std::tie(a.terrain, a.foot, a.variant) < std::tie(b.terrain, b.foot, b.variant);
}
bool stride_order(const StrideRow& a, const StrideRow& b) {
  return std::tie(a.terrain, a.foot, a.variant, a.stride) < std::tie(b.terrain, b.foot, b.variant, b.stride);
}
bool event_order(const EventRow& a, const EventRow& b) {
  return std::tie(a.terrain, a.foot, a.variant, a.t_s, a.type, a.x_m) <
         std::tie(b.terrain, b.foot, b.variant, b.t_s, b.type, b.x_m);
}

}  // namespace hop
