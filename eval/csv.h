// csv.h: headers, fixed-precision formatting and strict parsing of the evaluator's CSV files.
//
// Numbers are written with std::to_chars (locale independent) at a fixed precision per column
// (docs/evaluation.md); undefined values (NaN, -1 for stride_period and chaotic) are empty cells.
// Every header and row ends with '\n'. Parsing is strict: exact header, exact column count, whole
// cells as numbers, known names; errors name the file, line and column.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rows.h"

namespace hop {

/// A malformed CSV cell, row or header; the message names where (file:line) and the column.
struct CsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string runs_csv_header();
std::string format_csv(const RunRow& r);
std::string strides_csv_header();
std::string format_csv(const StrideRow& r);
std::string events_csv_header();
std::string format_csv(const EventRow& r);
std::string summary_csv_header();
std::string format_csv(const SummaryRow& r);
std::string comparisons_csv_header();
std::string format_csv(const ComparisonRow& r);

/// One data line (without or with its '\n'); `where` is e.g. "out/runs.csv:12".
RunRow parse_run_row(const std::string& line, const std::string& where);
StrideRow parse_stride_row(const std::string& line, const std::string& where);
EventRow parse_event_row(const std::string& line, const std::string& where);
SummaryRow parse_summary_row(const std::string& line, const std::string& where);
ComparisonRow parse_comparison_row(const std::string& line, const std::string& where);

/// Whole files; the header must match exactly, or be that of an older layout still read
/// (docs/schema.md: runs.csv of schema 3, events.csv of schema 2, whose missing columns are unknown
/// or derived). Throw CsvError (also for a file that cannot be read).
std::vector<RunRow> read_runs_csv(const std::string& path);
std::vector<StrideRow> read_strides_csv(const std::string& path);
std::vector<EventRow> read_events_csv(const std::string& path);

/// The unit of events.csv `value` for an event type: "m" (slip, skid: distance), "s" (arm_touch,
/// torque_limit: duration), "cause_code" (fall, sim_error: the FallCause number); "" for an unknown type.
const char* event_value_unit(const std::string& type);

/// A value rounded as the CSV writes it at `precision` decimals (format then parse): the evaluator
/// computes stride chaos from the rounded lengths so that `hopbench report` reproduces it exactly.
double csv_rounded(double v, int precision);

/// Free text made safe for an unquoted CSV cell: commas become ';', quotes '\'', line breaks
/// and other control characters ' '.
std::string csv_safe_text(const std::string& text);

/// Decimals of strides.csv length_m (the precision csv_rounded uses for stride lengths).
constexpr int kStrideLengthPrecision = 4;

// --- sorting: every file's rows by terrain, foot, variant[, stride or t] ---
bool run_order(const RunRow& a, const RunRow& b);
bool stride_order(const StrideRow& a, const StrideRow& b);
bool event_order(const EventRow& a, const EventRow& b);

}  // namespace hop
