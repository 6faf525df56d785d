// csv_columns.h: the column-table machinery behind every CSV table (csv.cpp, csv_boundary.cpp; internal).
//
// Each CSV file is a table of columns: name, kind, precision and the row field it reads and
// writes. Formatting and strict parsing both walk the same table, so they cannot drift apart.
#pragma once

#include <sys/stat.h>

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "csv.h"

namespace hop {

struct BoundaryRow;
struct D50ComparisonRow;
struct BoundaryRegressionRow;

namespace csv_detail {

enum class Kind { Int, OptInt, Real, OptReal, Str, Outcome, Cause };

/// The default range of a number column: no column holds a larger magnitude (a larger one could not
/// be written back at its fixed precision).
constexpr double kCellMagnitudeMax = 1e15;

/// One column of a row type.
template <class Row>
struct Column {
  const char* name;
  Kind kind;
  int precision = 0;                        ///< decimals for reals
  int Row::*i = nullptr;
  double Row::*d = nullptr;
  std::string Row::*s = nullptr;
  Outcome Row::*o = nullptr;
  FallCause Row::*fc = nullptr;
  std::vector<std::string> choices = {};    ///< allowed strings; empty = any non-empty name
  bool may_be_empty = false;                ///< Str: empty allowed
  double lo = -kCellMagnitudeMax;           ///< Int, OptInt, Real, OptReal: smallest value read back
  double hi = kCellMagnitudeMax;            ///< ... and largest (an empty optional cell is not checked)
};

/// c, refusing to read back a value outside [lo, hi] ("out of range", naming file, line, column).
template <class Row>
Column<Row> in_range(Column<Row> c, double lo, double hi) {
  c.lo = lo;
  c.hi = hi;
  return c;
}

template <class Row>
Column<Row> int_col(const char* n, int Row::*f) { Column<Row> c{n, Kind::Int}; c.i = f; return c; }
template <class Row>
Column<Row> opt_int_col(const char* n, int Row::*f) { Column<Row> c{n, Kind::OptInt}; c.i = f; return c; }
template <class Row>
Column<Row> real_col(const char* n, int prec, double Row::*f) { Column<Row> c{n, Kind::Real, prec}; c.d = f; return c; }
template <class Row>
Column<Row> opt_real_col(const char* n, int prec, double Row::*f) { Column<Row> c{n, Kind::OptReal, prec}; c.d = f; return c; }
template <class Row>
Column<Row> str_col(const char* n, std::string Row::*f, std::vector<std::string> choices = {}, bool may_be_empty = false) {
  Column<Row> c{n, Kind::Str};
  c.s = f;
  c.choices = std::move(choices);
  c.may_be_empty = may_be_empty;
  return c;
}

/// A count: a non-negative int.
template <class Row>
Column<Row> count_col(const char* n, int Row::*f) {
  return in_range(int_col<Row>(n, f), 0, std::numeric_limits<int>::max());
}

template <class Row>
Column<Row> outcome_col(const char* n, Outcome Row::*f) { Column<Row> c{n, Kind::Outcome}; c.o = f; return c; }
template <class Row>
Column<Row> cause_col(const char* n, FallCause Row::*f) { Column<Row> c{n, Kind::Cause}; c.fc = f; return c; }

// cell-level helpers (csv.cpp)
void append_real(std::string& out, double v, int precision, bool optional, const char* column);
void append_int(std::string& out, int v, bool optional);
void append_str(std::string& out, const std::string& v, const char* column);
int parse_int_cell(const std::string& cell, bool optional, const std::string& where, const char* column);
double parse_real_cell(const std::string& cell, bool optional, const std::string& where, const char* column);
std::vector<std::string> split_line(const std::string& line);
/// Throws CsvError ("where: column C: CELL is out of range ...") when v is outside [lo, hi].
void check_cell_range(double v, double lo, double hi, const std::string& cell, const std::string& where,
                      const char* column);

/// Checks between the cells of one row (runs.csv: outcome and fall_cause agree, fall_time_s within
/// sim_time_s, ...), after every cell has been read. Row types without such checks use the template.
template <class Row>
void check_row(const Row&, const std::string&) {}
void check_row(const RunRow& r, const std::string& where);
void check_row(const EventRow& r, const std::string& where);
void check_row(const ComparisonRow& r, const std::string& where);
void check_row(const BoundaryRow& r, const std::string& where);
void check_row(const D50ComparisonRow& r, const std::string& where);
void check_row(const BoundaryRegressionRow& r, const std::string& where);

/// Fills the fields of columns that an older layout of the file does not have, where they follow
/// from the others (events.csv unit from type); the others keep the row's defaults ("unknown").
template <class Row>
void complete_row(Row&) {}
void complete_row(EventRow& r);

/// An older layout of a file that the readers still accept (docs/schema.md): the first `columns`
/// columns of the current table, written by schema version `version`.
struct Layout {
  int version = 0;
  std::size_t columns = 0;
};

template <class Row>
std::string header(const std::vector<Column<Row>>& cols) {
  std::string h;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    if (k) h += ',';
    h += cols[k].name;
  }
  h += '\n';
  return h;
}

template <class Row>
std::string format(const std::vector<Column<Row>>& cols, const Row& r) {
  std::string out;
  out.reserve(256);
  for (std::size_t k = 0; k < cols.size(); ++k) {
    const Column<Row>& c = cols[k];
    if (k) out += ',';
    switch (c.kind) {
      case Kind::Int: append_int(out, r.*(c.i), false); break;
      case Kind::OptInt: append_int(out, r.*(c.i), true); break;
      case Kind::Real: append_real(out, r.*(c.d), c.precision, false, c.name); break;
      case Kind::OptReal: append_real(out, r.*(c.d), c.precision, true, c.name); break;
      case Kind::Str: append_str(out, r.*(c.s), c.name); break;
      case Kind::Outcome: append_str(out, to_string(r.*(c.o)), c.name); break;
      case Kind::Cause: append_str(out, to_string(r.*(c.fc)), c.name); break;
    }
  }
  out += '\n';
  return out;
}

/// One row of the current layout, or of an older one with only the first `ncols` columns (0: all).
template <class Row>
Row parse(const std::vector<Column<Row>>& cols, const std::string& line, const std::string& where,
          std::size_t ncols = 0) {
  if (ncols == 0 || ncols > cols.size()) ncols = cols.size();
  std::vector<std::string> cells = split_line(line);
  if (cells.size() != ncols)
    throw CsvError(where + ": expected " + std::to_string(ncols) + " columns, found " +
                   std::to_string(cells.size()));
  Row r;
  for (std::size_t k = 0; k < ncols; ++k) {
    const Column<Row>& c = cols[k];
    const std::string& cell = cells[k];
    switch (c.kind) {
      case Kind::Int:
      case Kind::OptInt: {
        int v = parse_int_cell(cell, c.kind == Kind::OptInt, where, c.name);
        if (!cell.empty()) check_cell_range(v, c.lo, c.hi, cell, where, c.name);
        r.*(c.i) = v;
        break;
      }
      case Kind::Real:
      case Kind::OptReal: {
        double v = parse_real_cell(cell, c.kind == Kind::OptReal, where, c.name);
        if (!cell.empty()) check_cell_range(v, c.lo, c.hi, cell, where, c.name);
        r.*(c.d) = v;
        break;
      }
      case Kind::Str: {
        if (cell.empty() && !c.may_be_empty) throw CsvError(where + ": column " + c.name + ": empty");
        for (char ch : cell)
          if (static_cast<unsigned char>(ch) < 0x20)
            throw CsvError(where + ": column " + c.name + ": control character in '" + cell + "'");
        if (!c.choices.empty()) {
          bool ok = false;
          for (const std::string& ch : c.choices) ok = ok || ch == cell;
          if (!ok) throw CsvError(where + ": column " + c.name + ": unknown value '" + cell + "'");
        }
        r.*(c.s) = cell;
        break;
      }
      case Kind::Outcome:
        if (!parse_outcome(cell, &(r.*(c.o))))
          throw CsvError(where + ": column " + c.name + ": unknown value '" + cell + "'");
        break;
      case Kind::Cause:
        if (!parse_fall_cause(cell, &(r.*(c.fc))))
          throw CsvError(where + ": column " + c.name + ": unknown value '" + cell + "'");
        break;
    }
  }
  if (ncols < cols.size()) complete_row(r);
  check_row(r, where);
  return r;
}

/// A whole CSV file: the exact header, then one row per line, the last ending with '\n'; only a
/// regular file is read. `parse_line(line, where)` parses one row (where = "PATH:LINE").
/// The same, also accepting the header of an older layout in `older`: then
/// `parse_line(line, where, ncols)` gets the number of columns of that layout (0 for the current one).
template <class Row, class ParseLine>
std::vector<Row> read_table_layouts(const std::vector<Column<Row>>& cols, const std::vector<Layout>& older,
                                    const std::string& path, ParseLine parse_line) {
  struct stat st {};
  if (stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw CsvError(path + ": not a regular file (" + (S_ISDIR(st.st_mode) ? "a directory" : "a device, fifo or socket") +
                   ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CsvError(path + ": cannot open");
  std::string line, want = header(cols);
  want.pop_back();
  if (!std::getline(in, line)) throw CsvError(path + ":1: empty file (expected the header)");
  std::size_t ncols = 0;
  if (line != want) {
    for (const Layout& l : older) {
      std::vector<Column<Row>> part(cols.begin(), cols.begin() + static_cast<std::ptrdiff_t>(std::min(l.columns, cols.size())));
      std::string h = header(part);
      h.pop_back();
      if (line == h) ncols = part.size();
    }
    if (ncols == 0) throw CsvError(path + ":1: header differs from '" + want + "'");
  }
  std::vector<Row> rows;
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    const std::string where = path + ":" + std::to_string(n);
    if (in.eof()) throw CsvError(where + ": last line does not end with a newline");
    rows.push_back(parse_line(line, where, ncols));
  }
  return rows;
}

/// Reads a whole file: the exact header (or that of a layout in `older`), then one row per line
/// (the last line ends with '\n').
template <class Row>
std::vector<Row> read_file(const std::vector<Column<Row>>& cols, const std::vector<Layout>& older,
                           const std::string& path) {
  return read_table_layouts(cols, older, path,
                            [&cols](const std::string& line, const std::string& where, std::size_t ncols) {
                              return parse(cols, line, where, ncols);
                            });
}

}  // namespace csv_detail
}  // namespace hop
