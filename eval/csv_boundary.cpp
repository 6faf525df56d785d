// csv_boundary.cpp: the column tables of boundaries.csv, boundary_comparisons.csv and
// boundary_regression.csv, read and written by the same machinery as every other CSV (csv_columns.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "boundary.h"
#include "regression_adaptive.h"
#include "csv_columns.h"

namespace hop {
namespace csv_detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// a note cell: tokens joined by ';', each known (with an allowed prefix where given)
void check_note(const std::string& note, const std::vector<std::string>& prefixes,
                const std::vector<std::string>& extra, const std::string& where) {
  if (note.empty()) return;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = note.find(';', start);
    const std::string tok = note.substr(start, end == std::string::npos ? std::string::npos : end - start);
    bool ok = std::find(extra.begin(), extra.end(), tok) != extra.end();
    for (const std::string& pre : prefixes)
      for (const std::string& n : kFitNotes) ok = ok || tok == (pre.empty() ? n : pre + "_" + n);
    if (!ok) throw CsvError(where + ": column note: unknown note '" + tok + "'");
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

// an interval that is not ordered, or a point outside its interval, was not written by this code
void check_order(double low, double mid, double high, const char* what, const std::string& where) {
  auto above = [](double x, double y) { return std::isfinite(x) && std::isfinite(y) && x > y; };
  if (above(low, mid) || above(mid, high) || above(low, high)) throw CsvError(where + ": " + what + " out of order");
}

const std::vector<Column<BoundaryRow>>& boundary_cols() {
  using R = BoundaryRow;
  static const std::vector<Column<R>> c = {
      str_col<R>("foot", &R::foot),
      str_col<R>("variant", &R::variant),
      str_col<R>("terrain_class", &R::terrain_class),
      count_col<R>("runs", &R::runs),
      count_col<R>("falls", &R::falls),
      opt_real_col<R>("d50", 4, &R::d50),
      opt_real_col<R>("d50_low", 4, &R::d50_low),
      opt_real_col<R>("d50_high", 4, &R::d50_high),
      opt_real_col<R>("slope", 4, &R::slope),
      str_col<R>("note", &R::note, {}, true),
      opt_real_col<R>("lapse", 4, &R::lapse),
      str_col<R>("method", &R::method, {"logistic", "psi"}),
  };
  return c;
}

const std::vector<Column<D50ComparisonRow>>& comparison_cols() {
  using R = D50ComparisonRow;
  static const std::vector<Column<R>> c = {
      str_col<R>("a", &R::a),
      str_col<R>("b", &R::b),
      str_col<R>("terrain_class", &R::terrain_class),
      count_col<R>("terrains", &R::terrains),
      opt_real_col<R>("d50_a", 4, &R::d50_a),
      opt_real_col<R>("d50_b", 4, &R::d50_b),
      opt_real_col<R>("diff", 4, &R::diff),
      opt_real_col<R>("diff_low", 4, &R::diff_low),
      opt_real_col<R>("diff_high", 4, &R::diff_high),
      count_col<R>("replicates", &R::replicates),
      str_col<R>("note", &R::note, {}, true),
      str_col<R>("method", &R::method, {"logistic", "psi"}),
  };
  return c;
}

const std::vector<Column<BoundaryRegressionRow>>& regression_cols() {
  using R = BoundaryRegressionRow;
  static const std::vector<Column<R>> c = {
      str_col<R>("foot", &R::foot),
      str_col<R>("variant", &R::variant),
      str_col<R>("terrain_class", &R::terrain_class),
      count_col<R>("pairs", &R::pairs),
      opt_real_col<R>("base_d50", 4, &R::base_d50),
      opt_real_col<R>("cand_d50", 4, &R::cand_d50),
      opt_real_col<R>("diff", 4, &R::diff),
      opt_real_col<R>("diff_low", 4, &R::diff_low),
      opt_real_col<R>("diff_high", 4, &R::diff_high),
      str_col<R>("verdict", &R::verdict, {"regression", "improvement", "no_difference", ""}, true),
      str_col<R>("note", &R::note, {}, true),
      in_range(opt_real_col<R>("p_holm", 6, &R::p_holm), 0, 1),
  };
  return c;
}

}  // namespace

void check_row(const BoundaryRow& r, const std::string& where) {
  check_note(r.note, {""}, {"outside_range", "open_interval"}, where);
  if (r.falls > r.runs) throw CsvError(where + ": column falls: more falls than runs");
  check_order(r.d50_low, r.d50, r.d50_high, "d50_low, d50, d50_high", where);
}
void check_row(const D50ComparisonRow& r, const std::string& where) {
  check_note(r.note, {"a", "b"}, {kBootstrapNote, kUnpairedNote}, where);
  check_order(r.diff_low, kNaN, r.diff_high, "diff_low, diff_high", where);
}
void check_row(const BoundaryRegressionRow& r, const std::string& where) {
  check_note(r.note, {"base", "cand"}, {kBootstrapNote, kUnpairedNote}, where);
  check_order(r.diff_low, kNaN, r.diff_high, "diff_low, diff_high", where);
}

}  // namespace csv_detail

using namespace csv_detail;

std::string boundaries_csv_header() { return header(boundary_cols()); }
std::string format_csv(const BoundaryRow& r) { return format(boundary_cols(), r); }
BoundaryRow parse_boundary_row(const std::string& line, const std::string& where) {
  return parse(boundary_cols(), line, where);
}
std::vector<BoundaryRow> read_boundaries_csv(const std::string& path) { return read_file(boundary_cols(), {}, path); }

std::string boundary_comparisons_csv_header() { return header(comparison_cols()); }
std::string format_csv(const D50ComparisonRow& r) { return format(comparison_cols(), r); }
D50ComparisonRow parse_d50_comparison_row(const std::string& line, const std::string& where) {
  return parse(comparison_cols(), line, where);
}
std::vector<D50ComparisonRow> read_boundary_comparisons_csv(const std::string& path) {
  return read_file(comparison_cols(), {}, path);
}

std::string boundary_regression_csv_header() { return header(regression_cols()); }
std::string format_csv(const BoundaryRegressionRow& r) { return format(regression_cols(), r); }
BoundaryRegressionRow parse_boundary_regression_row(const std::string& line, const std::string& where) {
  return parse(regression_cols(), line, where);
}
std::vector<BoundaryRegressionRow> read_boundary_regression_csv(const std::string& path) {
  return read_file(regression_cols(), {}, path);
}

}  // namespace hop
