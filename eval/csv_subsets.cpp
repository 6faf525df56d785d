// csv_subsets.cpp: the column table of subsets.csv, read and written by the same machinery as every
// other CSV (csv_columns.h).
#include <string>
#include <vector>

#include "csv_columns.h"
#include "subsets.h"

namespace hop {
namespace csv_detail {

namespace {

const std::vector<Column<SubsetRow>>& subset_cols() {
  using R = SubsetRow;
  static const std::vector<Column<R>> c = {
      str_col<R>("foot", &R::foot),
      str_col<R>("variant", &R::variant),
      str_col<R>("b_foot", &R::b_foot, {}, true),
      str_col<R>("b_variant", &R::b_variant, {}, true),
      str_col<R>("measure", &R::measure),
      str_col<R>("subset", &R::subset),
      str_col<R>("statistic", &R::statistic,
                 {"share", "mean", "median", "p90", "min", "max", "welch", "paired_mean", "mcnemar", "rule"}),
      count_col<R>("n", &R::n),
      opt_int_col<R>("k", &R::k),
      opt_int_col<R>("b_k", &R::b_k),
      opt_real_col<R>("value", 6, &R::value),
      opt_real_col<R>("ci_low", 6, &R::ci_low),
      opt_real_col<R>("ci_high", 6, &R::ci_high),
      opt_real_col<R>("b_value", 6, &R::b_value),
      opt_real_col<R>("b_ci_low", 6, &R::b_ci_low),
      opt_real_col<R>("b_ci_high", 6, &R::b_ci_high),
      opt_int_col<R>("a_only", &R::a_only),
      opt_int_col<R>("b_only", &R::b_only),
      in_range(opt_real_col<R>("p_exact", 6, &R::p_exact), 0, 1),
      in_range(opt_real_col<R>("p_holm", 6, &R::p_holm), 0, 1),
  };
  return c;
}

}  // namespace

}  // namespace csv_detail

using namespace csv_detail;

std::string subsets_csv_header() { return header(subset_cols()); }
std::string format_csv(const SubsetRow& r) { return format(subset_cols(), r); }
SubsetRow parse_subset_row(const std::string& line, const std::string& where) { return parse(subset_cols(), line, where); }
std::vector<SubsetRow> read_subsets_csv(const std::string& path) { return read_file(subset_cols(), {}, path); }

}  // namespace hop
